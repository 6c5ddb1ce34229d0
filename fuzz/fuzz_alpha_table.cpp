// An alpha-by-lead-time table (forecast::read_alpha_table, CSV) from a file, then read at a few
// lead times: every input gives a table or an InputError.
#include "forecast/forecast.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;
using namespace workability;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "alpha.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] {
    const forecast::AlphaRule rule = forecast::read_alpha_table(path);
    for (double lead : {0.0, 1.5, 24.0, 1e6})
      if (const auto a = rule.at(lead); a && !(*a > 0.0 && *a <= 1.0)) std::abort();  // interpolation stays in (0, 1]
  });
  return 0;
}
