// All-or-nothing output: a command stages every file it will write, and commits them at the
// end as one step. The files are written into a hidden staging folder beside the output folder,
// which one rename then puts in place; a failure at any point removes the staging folder and
// leaves the output folder as it was (docs/architecture.md, "Errors").
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace workability {

/// Names from a user's file become file or folder names only through this: 1..64 characters of
/// A-Z a-z 0-9 . _ - (no separator, no leading dot, so never "", ".", ".." or a path). Returns
/// the name; InputError(file, where) naming the rule otherwise.
[[nodiscard]] const std::string& checked_file_name(const std::string& name, const std::string& file, const std::string& where);

/// The file every output folder holds, so that a later run knows it may replace the folder.
inline constexpr const char* output_marker_file = ".workability-output";

class OutputFolder {
 public:
  explicit OutputFolder(std::string folder) : folder_(std::move(folder)) {}

  /// Stages a file (name relative to the folder, may contain sub-folders).
  void add(std::string name, std::string content);
  /// Stages a line for OUT/notes.txt: what was normalised, skipped or assumed, so that
  /// nothing is changed silently.
  /// Adds a line to notes.txt; a line already noted is not repeated.
  void note(std::string line);
  [[nodiscard]] const std::vector<std::string>& notes() const { return notes_; }

  /// Writes every staged file (notes.txt too when there are notes, and the marker file) and puts
  /// the folder in place. The folder must be new, empty, or an earlier output of this program
  /// (it holds the marker file), which it then replaces whole; anything else is refused, so a
  /// user's own files are never overwritten or mixed with results. Throws InputError naming the
  /// folder when it cannot be written; nothing is left behind then.
  void commit();
  [[nodiscard]] const std::string& folder() const { return folder_; }
  [[nodiscard]] std::vector<std::string> file_names() const;

 private:
  std::string folder_;
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> notes_;
};

}  // namespace workability
