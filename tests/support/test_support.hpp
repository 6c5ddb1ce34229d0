// Test support: paths to the team's reference data and the repository, and a skip helper.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

namespace workability::test {

/// ../shared/data beside the checkout (absent in a user's clone).
[[nodiscard]] std::filesystem::path shared_data();
/// The repository root (climates/, vessels/, criteria/ ...).
[[nodiscard]] std::filesystem::path source_dir();
/// A fresh empty temporary folder for one test, of this process alone (its id is in the name),
/// removed when the process exits.
[[nodiscard]] std::filesystem::path temporary_folder(const std::string& name);
/// Writes text to a file (creating folders) and returns its path.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text);

/// The whole text of a file ("" when it cannot be read).
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

/// What the InputError thrown by f says (its one line), or "(no InputError)" if f throws none.
[[nodiscard]] std::string input_error_message(const std::function<void()>& f);

/// A validation table under docs/validation/: with WORKABILITY_UPDATE_VALIDATION=1 it is
/// (re)written from `text`; otherwise the committed file is compared with `text` cell by cell
/// (numbers within relative |y| + absolute, other cells exactly), so that the documentation
/// cannot drift from the code. A table whose .md states another tolerance passes it here.
void check_or_update_validation_table(const std::string& name, const std::string& text, double relative = 1e-6,
                                      double absolute = 1e-12);

}  // namespace workability::test

/// Skips the current test with a clear message when a file of ../shared/data is missing.
#define WORKABILITY_REQUIRE_SHARED(relative_path)                                                   \
  do {                                                                                              \
    if (!std::filesystem::exists(::workability::test::shared_data() / (relative_path)))             \
      GTEST_SKIP() << "reference data " << (::workability::test::shared_data() / (relative_path))   \
                   << " is absent (../shared/data is not beside this checkout); skipping";         \
  } while (false)
