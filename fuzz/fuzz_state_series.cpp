// The state series of a series climate (read_state_series, state_series.csv) for a climate of
// 8 states on a 3 h step, and of 2 states on a 1 h step.
#include "climate/io/series_climate.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "state_series.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::climate::series::read_state_series(path, 8, 3.0); });
  wf::expect_value_or_input_error([&] { (void)workability::climate::series::read_state_series(path, 2, 1.0); });
  return 0;
}
