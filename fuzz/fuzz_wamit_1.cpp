// A WAMIT .1 file (added mass and damping) read through read_wamit with the other files of a
// minimal case fixed.
#include "fuzz_support.hpp"
#include "hydro/io/wamit.hpp"
#include "wamit_case.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = wf::write_wamit_case("1");
  wf::write_file(prefix + ".1", wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit(prefix); });
  return 0;
}
