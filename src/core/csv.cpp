#include "core/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability::csv {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_line(std::string_view line, char separator) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto end = line.find(separator, start);
    cells.emplace_back(trim(line.substr(start, end == std::string_view::npos ? line.npos : end - start)));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return cells;
}

std::optional<double> to_number(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<double> parse_number_list(std::string_view text, const std::string& field, Order order,
                                      std::string_view what) {
  const std::vector<std::string> cells = split_line(text);
  std::vector<double> values;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto v = to_number(cells[i]);
    if (!v) throw InputError(field, "", fmt::format("expected comma-separated {}, got '{}'", what, cells[i]));
    if (order == Order::strictly_ascending && i > 0 && !(*v > values.back()))
      throw InputError(field, "", fmt::format("expected strictly ascending {}; '{}' follows '{}'", what, cells[i], cells[i - 1]));
    values.push_back(*v);
  }
  return values;
}

Table parse(std::string_view text, const std::string& path) {
  Table table;
  table.path = path;
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto end = text.find('\n', pos);
    const std::string_view line = text.substr(pos, end == std::string_view::npos ? text.npos : end - pos);
    ++line_number;
    pos = (end == std::string_view::npos) ? text.size() + 1 : end + 1;
    const std::string_view trimmed = trim(line);
    if (trimmed.empty()) continue;
    if (trimmed.front() == '#') {
      if (table.header.empty()) table.comments.emplace_back(trim(trimmed.substr(1)));
      continue;
    }
    auto cells = split_line(trimmed);
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size())
      throw InputError(path, fmt::format("line {}", line_number),
                       fmt::format("expected {} cells as in the header, got {}", table.header.size(), cells.size()));
    table.rows.push_back(Row{line_number, std::move(cells)});
  }
  if (table.header.empty()) throw InputError(path, "", "no header line: the file is empty or all comments");
  return table;
}

Table read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file (missing or unreadable)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

std::optional<std::size_t> Table::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::size_t Table::column(std::string_view name) const {
  if (auto i = find_column(name)) return *i;
  std::string accepted;
  for (const auto& h : header) accepted += (accepted.empty() ? "" : ", ") + h;
  throw InputError(path, "header", fmt::format("missing column '{}' (the header has: {})", name, accepted));
}

double Table::number(const Row& row, std::size_t column_index) const {
  const auto value = to_number(row.cells.at(column_index));
  if (!value)
    throw InputError(path, fmt::format("line {}, column {}", row.line, header.at(column_index)),
                     fmt::format("expected a finite number, got '{}'", row.cells[column_index]));
  return *value;
}

long Table::integer(const Row& row, std::size_t column_index) const {
  const std::string_view s = trim(row.cells.at(column_index));
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size())
    throw InputError(path, fmt::format("line {}, column {}", row.line, header.at(column_index)),
                     fmt::format("expected a whole number, got '{}'", row.cells[column_index]));
  return value;
}

const std::string& Table::text(const Row& row, std::size_t column_index) const {
  return row.cells.at(column_index);
}

std::string format_number(double value) {
  if (!std::isfinite(value)) throw std::logic_error("a NaN or infinite value was about to be written to a report");
  if (value == 0.0) return "0";  // also folds -0
  return fmt::format("{:.10g}", value);
}

Writer::Writer(std::vector<std::string> header) : columns_(header.size()) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) text_ += ',';
    text_ += header[i];
  }
  text_ += '\n';
}

Writer& Writer::cell(double value) { return cell(std::string_view(format_number(value))); }

Writer& Writer::cell(long long value) { return cell(std::string_view(std::to_string(value))); }

Writer& Writer::cell(std::string_view s) {
  if (cells_in_row_ > 0) text_ += ',';
  text_ += s;
  ++cells_in_row_;
  return *this;
}

void Writer::end_row() {
  if (cells_in_row_ != columns_)
    throw std::logic_error(fmt::format("CSV row has {} cells, header has {}", cells_in_row_, columns_));
  text_ += '\n';
  cells_in_row_ = 0;
}

}  // namespace workability::csv
