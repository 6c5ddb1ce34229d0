// A study file (read_study, TOML), placed in a reports/ folder whose siblings vessels/,
// criteria/ and climates/ link to the source tree's, so that the shipped studies' relative
// paths resolve as they do in the repository.
#include <filesystem>

#include "fuzz_support.hpp"
#include "study/study_spec.hpp"

namespace wf = workability::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = [] {
    const auto root = wf::sub_dir("study");
    for (const char* sibling : {"vessels", "criteria", "climates"})
      if (!std::filesystem::exists(root / sibling))
        std::filesystem::create_directory_symlink(wf::source_dir() / sibling, root / sibling);
    return (wf::sub_dir("study/reports") / "study.toml").string();
  }();
  wf::write_file(path, wf::as_text(data, size));
  wf::expect_value_or_input_error([&] { (void)workability::study::read_study(path); });
  return 0;
}
