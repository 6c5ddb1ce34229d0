#include "core/output_folder.hpp"

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace workability {

const std::string& checked_file_name(const std::string& name, const std::string& file, const std::string& where) {
  const bool allowed = !name.empty() && name.size() <= 64 && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](char c) {
                         return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                                c == '_' || c == '-';
                       });
  if (!allowed)
    throw InputError(file, where, "'" + name + "' cannot name an output folder: use 1 to 64 letters, digits, '.', '_' "
                                  "or '-', not starting with '.'");
  return name;
}

void OutputFolder::add(std::string name, std::string content) {
  for (auto& [existing, text] : files_)
    if (existing == name) {
      text = std::move(content);
      return;
    }
  files_.emplace_back(std::move(name), std::move(content));
}

std::vector<std::string> OutputFolder::file_names() const {
  std::vector<std::string> names;
  for (const auto& [name, text] : files_) names.push_back(name);
  if (!notes_.empty()) names.emplace_back("notes.txt");
  return names;
}

void OutputFolder::commit() {
  namespace fs = std::filesystem;
  auto files = files_;
  if (!notes_.empty()) {
    std::string text;
    for (const auto& line : notes_) text += line + '\n';
    files.emplace_back("notes.txt", std::move(text));
  }
  std::vector<std::pair<fs::path, fs::path>> renames;
  std::error_code ec;
  // First write every file under a temporary name; only when all are written, rename them.
  for (const auto& [name, text] : files) {
    const fs::path target = fs::path(folder_) / name;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError(folder_, "", "cannot create the output folder: " + ec.message());
    const fs::path temporary = target.string() + ".tmp";
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      for (const auto& [t, _] : renames) fs::remove(t, ec);
      fs::remove(temporary, ec);
      throw InputError(target.string(), "", "cannot write the output file");
    }
    renames.emplace_back(temporary, target);
  }
  for (const auto& [temporary, target] : renames) {
    fs::rename(temporary, target, ec);
    if (ec) throw InputError(target.string(), "", "cannot rename the output file into place: " + ec.message());
  }
}

}  // namespace workability
