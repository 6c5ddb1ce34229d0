#include "core/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/text_file.hpp"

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

namespace {

// The values of "FROM:STEP:TO" (FROM, FROM + STEP, ... up to TO) or of a comma list, unsorted,
// refusing at once a range or list of more than max_count values. `lowest` is the smallest FROM
// or value allowed (inclusive or not); the caller checks the rest.
std::vector<double> grid_values(std::string_view text, const std::string& field, std::size_t max_count,
                                std::string_view what, double lowest, bool lowest_allowed) {
  std::vector<double> out;
  const auto below = [&](double v) { return lowest_allowed ? !(v >= lowest) : !(v > lowest); };
  if (text.find(':') != std::string_view::npos) {
    std::vector<double> parts;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find(':', start), text.size());
      const auto v = to_number(trim(text.substr(start, end - start)));
      if (!v) throw InputError(field, "", fmt::format("expected FROM:STEP:TO in {}, got '{}'", what, text));
      parts.push_back(*v);
      start = end + 1;
    }
    if (parts.size() != 3 || below(parts[0]) || !(parts[1] > 0.0) || !(parts[2] >= parts[0]))
      throw InputError(field, "",
                       fmt::format("expected FROM:STEP:TO with {:g} {} FROM <= TO and STEP > 0, got '{}'", lowest,
                                   lowest_allowed ? "<=" : "<", text));
    const double count = std::floor((parts[2] - parts[0]) / parts[1] + 1e-6) + 1.0;
    if (count > static_cast<double>(max_count))
      throw InputError(field, "", fmt::format("'{}' gives {:.4g} values, more than the {} allowed", text, count, max_count));
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
      out.push_back(parts[0] + static_cast<double>(k) * parts[1]);
  } else {
    out = parse_number_list(text, field, Order::any, what);
    for (double v : out)
      if (below(v)) throw InputError(field, "", fmt::format("expected {} {} {:g}, got '{}'", what, lowest_allowed ? ">=" : ">", lowest, v));
    if (out.size() > max_count)
      throw InputError(field, "", fmt::format("{} values, more than the {} allowed", out.size(), max_count));
  }
  return out;
}

}  // namespace

std::vector<double> parse_number_grid(std::string_view text, const std::string& field, std::size_t max_count,
                                      std::string_view what) {
  std::vector<double> out = grid_values(text, field, max_count, what, 0.0, false);
  std::sort(out.begin(), out.end());
  if (std::adjacent_find(out.begin(), out.end()) != out.end())
    throw InputError(field, "", fmt::format("the {} must be distinct", what));
  return out;
}

std::vector<double> parse_heading_grid(std::string_view text, const std::string& field) {
  // "numbers in degrees" keeps the message of a cell that is not a number as the raos command
  // has always given it (docs/formats.md, "Heading lists").
  std::vector<double> out = grid_values(text, field, max_heading_count, "numbers in degrees", 0.0, true);
  for (double v : out)
    if (v > 360.0) throw InputError(field, "", fmt::format("expected headings in 0..360 deg, got {:g}", v));
  std::sort(out.begin(), out.end());
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i] == out[i - 1]) throw InputError(field, "", fmt::format("heading {:g} deg is given twice", out[i]));
  if (out.size() > 1 && out.front() == 0.0 && out.back() == 360.0)
    throw InputError(field, "", "headings 0 and 360 deg are the same direction; give one of them");
  return out;
}

Table parse(std::string_view text, const std::string& path) {
  text = without_byte_order_mark(text);
  Table table;
  table.path = path;
  std::size_t line_number = 0, cell_count = 0;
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
    cell_count += cells.size();
    if (cell_count > max_csv_cells)
      throw InputError(path, fmt::format("line {}", line_number),
                       fmt::format("more than {} cells: too large a table to read", max_csv_cells));
    table.rows.push_back(Row{line_number, std::move(cells)});
  }
  if (table.header.empty()) throw InputError(path, "", "no header line: the file is empty or all comments");
  return table;
}

Table read_file(const std::string& path) {
  return parse(read_text_file(path, "a CSV file"), path);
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

namespace {

// With decimals >= 0 fixed decimals, < 0 that many significant digits, none every digit.
std::string format_with_decimals(double value, std::optional<int> decimals) {
  if (!decimals) return format_number(value);
  if (!std::isfinite(value)) throw std::logic_error("a NaN or infinite value was about to be written to a report");
  std::string s = *decimals < 0 ? fmt::format("{:.{}g}", value, -*decimals) : fmt::format("{:.{}f}", value, *decimals);
  // -0.0 and its rounded forms ("-0.00") read as zero.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

Precision parse_precision(std::string_view text, const std::string& field) {
  if (text == "engineering") return Precision::engineering;
  if (text == "full") return Precision::full;
  throw InputError(field, "", "expected engineering or full, got '" + std::string(text) + "'");
}

std::optional<int> engineering_decimals(std::string_view c) {
  auto contains = [&](std::string_view part) { return c.find(part) != std::string_view::npos; };
  auto ends = [&](std::string_view suffix) { return c.size() >= suffix.size() && c.substr(c.size() - suffix.size()) == suffix; };
  if (contains("probability") || contains("fraction")) return -6;
  if (contains("cost")) return 0;
  if (contains("interruptions")) return 2;
  if (contains("utilisation")) return 3;
  if (ends("_m_s2")) return 3;  // accelerations
  if (ends("_pct") || ends("_deg") || ends("_h")) return 1;
  if (ends("_m") || ends("_s")) return 2;
  return std::nullopt;
}

std::string format_number(double value, std::string_view column, Precision precision) {
  if (precision == Precision::full) return format_number(value);
  return format_with_decimals(value, engineering_decimals(column));
}

Writer::Writer(std::vector<std::string> header, Precision precision) : columns_(header.size()) {
  for (const auto& h : header)
    decimals_.push_back(precision == Precision::engineering ? engineering_decimals(h) : std::nullopt);
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) text_ += ',';
    text_ += header[i];
  }
  text_ += '\n';
}

Writer& Writer::cell(double value) {
  const std::optional<int> d = cells_in_row_ < decimals_.size() ? decimals_[cells_in_row_] : std::nullopt;
  return cell(std::string_view(format_with_decimals(value, d)));
}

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
