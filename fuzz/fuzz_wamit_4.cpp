// A WAMIT .4 file (motion RAOs) read by read_wamit_raos, without and with ULEN given.
#include "fuzz_support.hpp"
#include "response/io/wamit_rao.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = (wf::sub_dir("wamit4") / "case.4").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::response::read_wamit_raos(path); });
  workability::response::WamitRaoReadOptions options;
  options.ulen_m = 10.0;
  wf::expect_value_or_input_error([&] { (void)workability::response::read_wamit_raos(path, options); });
  return 0;
}
