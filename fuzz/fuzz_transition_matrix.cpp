// A transition matrix CSV: read_transition_matrix and read_monthly_transition_matrices on the
// same bytes (the monthly form is the same table with a month column in front).
#include "climate/io/climate_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "transition_matrix.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::climate::read_transition_matrix(path); });
  wf::expect_value_or_input_error([&] { (void)workability::climate::read_monthly_transition_matrices(path); });
  return 0;
}
