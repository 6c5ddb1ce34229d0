// An RAO table in the project's CSV format (read_rao_csv).
#include "fuzz_support.hpp"
#include "response/io/rao_csv.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "raos.csv").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::response::read_rao_csv(path); });
  return 0;
}
