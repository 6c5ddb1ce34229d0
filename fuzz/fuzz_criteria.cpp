// A criteria set (read_criteria, TOML) from a file, as the commands read it.
#include "fuzz_support.hpp"
#include "workability/io/criteria_reader.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "criteria.toml").string();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::operability::read_criteria(path); });
  return 0;
}
