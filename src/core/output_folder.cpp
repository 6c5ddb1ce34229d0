#include "core/output_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability {

void OutputFolder::note(std::string line) {
  if (std::find(notes_.begin(), notes_.end(), line) == notes_.end()) notes_.push_back(std::move(line));
}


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
  // Names are built by the program from checked parts; a path that leaves the folder is a bug.
  const std::filesystem::path relative(name);
  if (name.empty() || relative.is_absolute() ||
      std::any_of(relative.begin(), relative.end(), [](const auto& part) { return part == ".." || part == "."; }))
    throw std::logic_error("OutputFolder::add: '" + name + "' is not a relative path inside the folder");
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

namespace {

namespace fs = std::filesystem;

/// Removes a staging or set-aside folder when the commit does not get to the end.
class RemoveOnExit {
 public:
  explicit RemoveOnExit(fs::path path) : path_(std::move(path)) {}
  ~RemoveOnExit() {
    if (path_.empty()) return;
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  RemoveOnExit(const RemoveOnExit&) = delete;
  RemoveOnExit& operator=(const RemoveOnExit&) = delete;
  void release() { path_.clear(); }

 private:
  fs::path path_;
};

/// A sibling of `target` that no other run uses: ".NAME.KIND-PID-N".
fs::path sibling(const fs::path& target, const std::string& kind) {
  static int counter = 0;
  return target.parent_path() / fmt::format(".{}.{}-{}-{}", target.filename().string(), kind, ::getpid(), ++counter);
}

}  // namespace

void OutputFolder::commit() {
  std::error_code ec;
  fs::path target = fs::path(folder_).lexically_normal();
  if (target.has_filename() == false) target = target.parent_path();  // "out/" names "out"
  if (target.empty() || target == "." || target == ".." || target.filename() == "..")
    throw InputError(folder_, "", "cannot be the output folder: name a new folder (e.g. out/run1)");

  // Decide first whether the folder may be written at all, before anything is created.
  bool replace = false;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      throw InputError(folder_, "", "exists and is not a folder; name a new output folder");
    const bool empty = fs::is_empty(target, ec);
    if (ec) throw InputError(folder_, "", "cannot read the output folder: " + ec.message());
    if (!empty) {
      if (!fs::is_regular_file(target / output_marker_file))
        throw InputError(folder_, "",
                         "exists and holds files that are not an earlier Workability output; name a new or empty "
                         "output folder (nothing was written)");
      replace = true;
    }
  }

  auto files = files_;
  if (!notes_.empty()) {
    std::string text;
    for (const auto& line : notes_) text += line + '\n';
    files.emplace_back("notes.txt", std::move(text));
  }
  files.emplace_back(output_marker_file, "Written by workability " WORKABILITY_VERSION
                                         "; a later run may replace this folder whole.\n");

  if (!target.parent_path().empty()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError(folder_, "", "cannot create the output folder's parent: " + ec.message());
  }
  const fs::path staging = sibling(target, "staging");
  RemoveOnExit remove_staging(staging);
  fs::create_directory(staging, ec);
  if (ec) throw InputError(folder_, "", "cannot create the output folder: " + ec.message());
  for (const auto& [name, text] : files) {
    const fs::path file = staging / name;
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw InputError((target / name).string(), "", "cannot create the folder: " + ec.message());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw InputError((target / name).string(), "", "cannot write the output file");
  }

  // One rename puts the new folder in place. An earlier output is set aside first and removed
  // only once the new one is in place; if the rename fails it is put back.
  if (replace) {
    const fs::path previous = sibling(target, "previous");
    fs::rename(target, previous, ec);
    if (ec) throw InputError(folder_, "", "cannot replace the earlier output: " + ec.message());
    fs::rename(staging, target, ec);
    if (ec) {
      std::error_code restore;
      fs::rename(previous, target, restore);
      throw InputError(folder_, "", "cannot put the output folder in place: " + ec.message());
    }
    remove_staging.release();
    fs::remove_all(previous, ec);  // the new output is in place; a leftover here is harmless
    return;
  }
  if (fs::exists(target)) fs::remove(target, ec);  // an empty folder
  fs::rename(staging, target, ec);
  if (ec) throw InputError(folder_, "", "cannot put the output folder in place: " + ec.message());
  remove_staging.release();
}

}  // namespace workability
