// A minimal WAMIT case (one period of 10 s, one heading of 180 deg, form 2 .frc) for the
// targets that fuzz one file of a case and need the others to be valid.
#pragma once

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "fuzz_support.hpp"

namespace workability::fuzz {

/// Writes prefix.1, .3, .hst and .frc of the minimal case, except the one with extension
/// `except` (the fuzzed one); returns the prefix. Called once per process.
inline std::string write_wamit_case(const std::string& except) {
  const auto prefix = (sub_dir("wamit") / "case").string();
  std::string one, three, hst;
  for (int i = 1; i <= 6; ++i) {
    for (int j = 1; j <= 6; ++j) {
      const double a = i == j ? 1.0 : 0.0;
      one += fmt::format("{:.6E} {} {} {:.6E} {:.6E}\n", 10.0, i, j, a, 0.1 * a);
      hst += fmt::format("{} {} {:.6E}\n", i, j, i == j && i >= 3 && i <= 5 ? 1.0 : 0.0);
    }
    three += fmt::format("{:.6E} {:.6E} {} {:.6E} {:.6E} {:.6E} {:.6E}\n", 10.0, 180.0, i, 1.0, 0.0, 1.0, 0.0);
  }
  const std::string frc = "minimal case (IALTFRC=2)\n1 0 1 1 0 0 0 0 0\n1025\n0 0 -1\n0\n0\n0\n";
  const std::pair<const char*, const std::string*> files[] = {{"1", &one}, {"3", &three}, {"hst", &hst}, {"frc", &frc}};
  for (const auto& [ext, text] : files)
    if (except != ext) write_file(prefix + "." + ext, *text);
  return prefix;
}

}  // namespace workability::fuzz
