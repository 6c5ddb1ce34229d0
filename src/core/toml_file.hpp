// TOML manifests (climates, criteria, studies, vessels) read through one small type that
// names the file and the dotted field in every message, and rejects unknown keys with the
// list of accepted ones (a misspelt key would otherwise be ignored silently).
// toml11 stays behind this header.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace workability {

class TomlTable {
 public:
  /// Parses a file; a syntax error becomes an InputError naming file and line.
  [[nodiscard]] static TomlTable read_file(const std::string& path);
  /// Parses text in memory; `path` is used in messages.
  [[nodiscard]] static TomlTable parse(const std::string& text, const std::string& path);

  [[nodiscard]] bool contains(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key) const;  ///< integer or float, finite
  [[nodiscard]] std::optional<double> optional_number(std::string_view key) const;
  [[nodiscard]] std::int64_t integer(std::string_view key) const;
  [[nodiscard]] std::optional<std::int64_t> optional_integer(std::string_view key) const;
  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::optional<std::string> optional_string(std::string_view key) const;
  [[nodiscard]] std::optional<bool> optional_boolean(std::string_view key) const;
  [[nodiscard]] std::vector<double> numbers(std::string_view key) const;  ///< array of numbers
  [[nodiscard]] std::vector<std::string> strings(std::string_view key) const;
  [[nodiscard]] TomlTable table(std::string_view key) const;
  [[nodiscard]] std::optional<TomlTable> optional_table(std::string_view key) const;
  [[nodiscard]] std::vector<TomlTable> tables(std::string_view key) const;  ///< [[key]] arrays
  [[nodiscard]] std::vector<std::string> keys() const;

  /// Throws InputError if the table has a key not in `accepted`, listing the accepted ones.
  void check_keys(std::initializer_list<std::string_view> accepted) const;

  [[nodiscard]] const std::string& file() const { return file_; }
  /// "table.key" as the user would look for it in the file.
  [[nodiscard]] std::string field(std::string_view key) const;
  /// Directory of the file, for resolving relative paths inside manifests.
  [[nodiscard]] std::string directory() const;
  /// Resolves a path given in the file relative to the file's directory.
  [[nodiscard]] std::string resolve(const std::string& relative) const;

  struct Node;  // toml11 value, defined in the .cpp

 private:
  TomlTable(std::shared_ptr<const Node> root, const void* node, std::string file, std::string prefix);
  [[nodiscard]] const void* find(std::string_view key) const;

  std::shared_ptr<const Node> root_;
  const void* node_ = nullptr;  // a toml::value inside *root_
  std::string file_;
  std::string prefix_;
};

/// `text` as a TOML basic string: in double quotes, with '"', '\' and the control characters
/// escaped (TOML 1.0, "String"), for the manifests the project writes.
[[nodiscard]] std::string toml_string(std::string_view text);

}  // namespace workability
