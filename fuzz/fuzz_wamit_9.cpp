// A WAMIT .9 file (mean drift): read_wamit_mean_drift on a grid of 3 periods and 2 headings,
// then read_wamit with the other files of a minimal case fixed (a 1 x 1 grid).
#include <numbers>

#include "fuzz_support.hpp"
#include "hydro/io/wamit.hpp"
#include "wamit_case.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = wf::write_wamit_case("9");
  wf::write_file(prefix + ".9", wf::as_text(data, size));
  const double pi = std::numbers::pi;
  const std::vector<double> omega{2 * pi / 20.0, 2 * pi / 10.0, 2 * pi / 5.0};
  const std::vector<double> heading{0.0, pi};
  wf::expect_value_or_input_error(
      [&] { (void)workability::hydro::read_wamit_mean_drift(prefix + ".9", omega, heading, 1025.0, 9.81, 1.0); });
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit(prefix); });
  return 0;
}
