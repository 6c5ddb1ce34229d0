#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace workability::test {

std::filesystem::path shared_data() { return std::filesystem::path(WORKABILITY_SHARED_DATA); }

std::filesystem::path source_dir() { return std::filesystem::path(WORKABILITY_SOURCE_DIR); }

namespace {
// The folders this process made, removed when it exits (each test is a process of its own).
std::vector<std::filesystem::path>& made_folders() {
  static std::vector<std::filesystem::path> folders;
  return folders;
}
void remove_made_folders() {
  std::error_code ec;
  for (const auto& dir : made_folders()) std::filesystem::remove_all(dir, ec);
}
}  // namespace

std::filesystem::path temporary_folder(const std::string& name) {
  // The process id keeps tests that share a name apart when CTest runs them side by side.
  const auto dir = std::filesystem::temp_directory_path() / ("workability_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  if (made_folders().empty()) std::atexit(remove_made_folders);
  made_folders().push_back(dir);
  return dir;
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string input_error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

void check_or_update_validation_table(const std::string& name, const std::string& text, double relative, double absolute) {
  const auto path = source_dir() / "docs/validation" / name;
  const char* update = std::getenv("WORKABILITY_UPDATE_VALIDATION");
  if (update != nullptr && std::string(update) == "1") {
    write_file(path, text);
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing; run with WORKABILITY_UPDATE_VALIDATION=1";
  const csv::Table committed = csv::read_file(path.string());
  const csv::Table computed = csv::parse(text, "computed");
  ASSERT_EQ(committed.header, computed.header) << name;
  ASSERT_EQ(committed.rows.size(), computed.rows.size()) << name;
  for (std::size_t r = 0; r < computed.rows.size(); ++r)
    for (std::size_t c = 0; c < computed.header.size(); ++c) {
      const auto& a = committed.rows[r].cells[c];
      const auto& b = computed.rows[r].cells[c];
      const auto x = csv::to_number(a), y = csv::to_number(b);
      if (x && y) EXPECT_NEAR(*x, *y, relative * std::abs(*y) + absolute) << name << " row " << r + 1 << " column " << computed.header[c];
      else EXPECT_EQ(a, b) << name << " row " << r + 1 << " column " << computed.header[c];
    }
}

}  // namespace workability::test
