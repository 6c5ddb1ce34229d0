// A WAMIT .3 file (excitation): read_wamit_complex_table with the period and the frequency
// convention, then read_wamit with the other files of a minimal case fixed.
#include "fuzz_support.hpp"
#include "hydro/io/wamit.hpp"
#include "wamit_case.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = wf::write_wamit_case("3");
  wf::write_file(prefix + ".3", wf::as_text(data, size));
  for (const bool period : {true, false})
    wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit_complex_table(prefix + ".3", period); });
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit(prefix); });
  return 0;
}
