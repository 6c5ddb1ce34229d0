// The run constants of a WAMIT case: the input is split on "\n====\n" lines into prefix.out,
// .cfg, .gdf and .pot (an empty part: that file is absent), read by read_wamit_constants and
// then by read_wamit with the .1, .3, .hst and .frc of a minimal case.
#include <filesystem>

#include "fuzz_support.hpp"
#include "hydro/io/wamit.hpp"
#include "wamit_case.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string prefix = wf::write_wamit_case("out");
  static const char* const extensions[] = {"out", "cfg", "gdf", "pot"};
  const auto parts = wf::split_parts(wf::as_text(data, size), std::size(extensions));
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string path = prefix + "." + extensions[k];
    if (parts[k].empty()) std::filesystem::remove(path);
    else wf::write_file(path, parts[k]);
  }
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit_constants(prefix); });
  wf::expect_value_or_input_error([&] { (void)workability::hydro::read_wamit(prefix); });
  return 0;
}
