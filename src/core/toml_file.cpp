#include "core/toml_file.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <toml.hpp>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace workability {

struct TomlTable::Node {
  toml::value value;
};

namespace {
std::string first_line(const std::string& s) {
  // toml11 messages span several lines; keep the informative first one and the line number.
  std::string out;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!out.empty()) out += ' ';
    out += line;
    if (out.size() > 200) break;
  }
  return out;
}

const toml::value& value_of(const void* n) { return *static_cast<const toml::value*>(n); }

/// The 1-based line of the first byte that does not continue a valid UTF-8 sequence (overlong
/// forms, surrogates and code points above U+10FFFF included), or 0 when the text is valid.
std::size_t first_invalid_utf8_line(std::string_view text) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c < 0x80) {
      ++i;
      continue;
    }
    // Lead byte: the sequence's length, its payload bits and the smallest code point it may carry.
    std::size_t length = 0;
    std::uint32_t code = 0, min = 0;
    if ((c & 0xE0) == 0xC0) {
      length = 2;
      code = c & 0x1Fu;
      min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3;
      code = c & 0x0Fu;
      min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4;
      code = c & 0x07u;
      min = 0x10000;
    } else {
      return line;
    }
    if (i + length > text.size()) return line;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return line;
      code = (code << 6) | (next & 0x3Fu);
    }
    if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return line;
    i += length;
  }
  return 0;
}
}  // namespace

TomlTable::TomlTable(std::shared_ptr<const Node> root, const void* node, std::string file, std::string prefix)
    : root_(std::move(root)), node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {}

TomlTable TomlTable::parse(const std::string& text, const std::string& path) {
  // TOML documents are UTF-8. Checked here, before toml11 sees the text: toml11 3.7 reads
  // outside its buffer while reporting invalid UTF-8 in a literal string.
  if (const std::size_t line = first_invalid_utf8_line(text))
    throw InputError(path, fmt::format("line {}", line), "not valid UTF-8 (a TOML file must be UTF-8 text)");
  try {
    std::istringstream in(text);
    auto root = std::make_shared<Node>(Node{toml::parse(in, path)});
    if (!root->value.is_table()) throw InputError(path, "", "expected a TOML table at the top level");
    const void* node = &root->value;
    return TomlTable(std::move(root), node, path, "");
  } catch (const toml::syntax_error& e) {
    throw InputError(path, "", "TOML syntax error: " + first_line(e.what()));
  }
}

TomlTable TomlTable::read_file(const std::string& path) {
  return parse(read_text_file(path, "a TOML file"), path);
}

std::string TomlTable::field(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::string TomlTable::directory() const {
  return std::filesystem::path(file_).parent_path().string();
}

std::string TomlTable::resolve(const std::string& relative) const {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  const auto dir = std::filesystem::path(file_).parent_path();
  return dir.empty() ? relative : (dir / p).string();
}

// Nodes of sub-tables point into the root's storage, which root_ keeps alive.
const void* TomlTable::find(std::string_view key) const {
  const auto& table = value_of(node_).as_table();
  const auto it = table.find(std::string(key));
  if (it == table.end()) return nullptr;
  return &it->second;
}

bool TomlTable::contains(std::string_view key) const { return find(key) != nullptr; }

std::optional<double> TomlTable::optional_number(std::string_view key) const {
  const void* n = find(key);
  if (!n) return std::nullopt;
  const auto& v = value_of(n);
  double x = 0.0;
  if (v.is_integer()) x = static_cast<double>(v.as_integer());
  else if (v.is_floating()) x = v.as_floating();
  else throw InputError(file_, "field " + field(key), "expected a number");
  if (!std::isfinite(x)) throw InputError(file_, "field " + field(key), "expected a finite number");
  return x;
}

double TomlTable::number(std::string_view key) const {
  if (auto x = optional_number(key)) return *x;
  throw InputError(file_, "field " + field(key), "missing (a number is required)");
}

std::optional<std::int64_t> TomlTable::optional_integer(std::string_view key) const {
  const void* n = find(key);
  if (!n) return std::nullopt;
  if (!value_of(n).is_integer()) throw InputError(file_, "field " + field(key), "expected a whole number");
  return value_of(n).as_integer();
}

std::int64_t TomlTable::integer(std::string_view key) const {
  if (auto x = optional_integer(key)) return *x;
  throw InputError(file_, "field " + field(key), "missing (a whole number is required)");
}

std::optional<std::string> TomlTable::optional_string(std::string_view key) const {
  const void* n = find(key);
  if (!n) return std::nullopt;
  if (!value_of(n).is_string()) throw InputError(file_, "field " + field(key), "expected a string");
  return std::string(value_of(n).as_string().str);
}

std::string TomlTable::string(std::string_view key) const {
  if (auto s = optional_string(key)) return *s;
  throw InputError(file_, "field " + field(key), "missing (a string is required)");
}

std::optional<bool> TomlTable::optional_boolean(std::string_view key) const {
  const void* n = find(key);
  if (!n) return std::nullopt;
  if (!value_of(n).is_boolean()) throw InputError(file_, "field " + field(key), "expected true or false");
  return value_of(n).as_boolean();
}

std::vector<double> TomlTable::numbers(std::string_view key) const {
  const void* n = find(key);
  if (!n) throw InputError(file_, "field " + field(key), "missing (an array of numbers is required)");
  if (!value_of(n).is_array()) throw InputError(file_, "field " + field(key), "expected an array of numbers");
  std::vector<double> out;
  for (const auto& item : value_of(n).as_array()) {
    if (item.is_integer()) out.push_back(static_cast<double>(item.as_integer()));
    else if (item.is_floating() && std::isfinite(item.as_floating())) out.push_back(item.as_floating());
    else throw InputError(file_, "field " + field(key), "expected an array of finite numbers");
  }
  return out;
}

std::vector<std::string> TomlTable::strings(std::string_view key) const {
  const void* n = find(key);
  if (!n) throw InputError(file_, "field " + field(key), "missing (an array of strings is required)");
  if (!value_of(n).is_array()) throw InputError(file_, "field " + field(key), "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& item : value_of(n).as_array()) {
    if (!item.is_string()) throw InputError(file_, "field " + field(key), "expected an array of strings");
    out.emplace_back(item.as_string().str);
  }
  return out;
}

std::optional<TomlTable> TomlTable::optional_table(std::string_view key) const {
  const void* n = find(key);
  if (!n) return std::nullopt;
  if (!value_of(n).is_table()) throw InputError(file_, "field " + field(key), "expected a table ([" + field(key) + "])");
  return TomlTable(root_, n, file_, field(key));
}

TomlTable TomlTable::table(std::string_view key) const {
  if (auto t = optional_table(key)) return *t;
  throw InputError(file_, "field " + field(key), "missing table [" + field(key) + "]");
}

std::vector<TomlTable> TomlTable::tables(std::string_view key) const {
  std::vector<TomlTable> out;
  const void* n = find(key);
  if (!n) return out;
  if (!value_of(n).is_array()) throw InputError(file_, "field " + field(key), "expected an array of tables ([[" + field(key) + "]])");
  std::size_t i = 0;
  for (const auto& item : value_of(n).as_array()) {
    if (!item.is_table()) throw InputError(file_, "field " + field(key), "expected an array of tables");
    out.push_back(TomlTable(root_, static_cast<const void*>(&item), file_, fmt::format("{}[{}]", field(key), i++)));
  }
  return out;
}

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : value_of(node_).as_table()) out.push_back(k);
  return out;
}

void TomlTable::check_keys(std::initializer_list<std::string_view> accepted) const {
  for (const auto& [k, v] : value_of(node_).as_table()) {
    bool known = false;
    for (auto a : accepted) known = known || (a == k);
    if (!known) {
      std::string list;
      for (auto a : accepted) list += (list.empty() ? "" : ", ") + std::string(a);
      throw InputError(file_, "field " + field(k), "unknown key (accepted: " + list + ")");
    }
  }
}

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (u < 0x20 || u == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
    else out += c;
  }
  return out + '"';
}

}  // namespace workability
