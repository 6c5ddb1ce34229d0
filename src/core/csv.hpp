// CSV tables as the project reads and writes them (docs/formats.md, "CSV conventions").
// Reading: comma separated, '#' starts a comment line, blank lines are skipped, the first
// non-comment line is the header, cells are trimmed. Every number is parsed with a message
// that names the file, the line and the column on failure.
// Writing: a header with units in every column name, numbers in a round-trippable form.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace workability::csv {

/// The most data cells a CSV table may have (about 640 MB as text cells): a century of hourly
/// records with ten columns is under 9 million (docs/formats/limits.md).
inline constexpr std::size_t max_csv_cells = 20'000'000;

struct Row {
  std::size_t line = 0;            ///< 1-based line number in the file
  std::vector<std::string> cells;  ///< trimmed cells, same count as the header
};

struct Table {
  std::string path;                 ///< as given, for messages
  std::vector<std::string> header;  ///< column names, trimmed
  std::vector<Row> rows;
  std::vector<std::string> comments;  ///< '#' lines before the header, without the '#'

  /// Index of a column; throws InputError naming the file and the accepted columns.
  [[nodiscard]] std::size_t column(std::string_view name) const;
  [[nodiscard]] std::optional<std::size_t> find_column(std::string_view name) const;
  /// The cell as a finite number; throws InputError with file, line and column otherwise.
  [[nodiscard]] double number(const Row& row, std::size_t column) const;
  [[nodiscard]] long integer(const Row& row, std::size_t column) const;
  [[nodiscard]] const std::string& text(const Row& row, std::size_t column) const;
};

/// Reads a whole CSV file. Rows with a different number of cells than the header are an error.
[[nodiscard]] Table read_file(const std::string& path);
/// Same, from text already in memory (path is used for messages only).
[[nodiscard]] Table parse(std::string_view text, const std::string& path);

/// Splits one line on commas and trims each cell (no quoting: our files need none).
[[nodiscard]] std::vector<std::string> split_line(std::string_view line, char separator = ',');
[[nodiscard]] std::string_view trim(std::string_view s);

/// Parses a finite double; std::nullopt for anything else (empty, text, nan, inf).
[[nodiscard]] std::optional<double> to_number(std::string_view s);

enum class Order { any, strictly_ascending };

/// Parses a list of finite numbers such as an option's "0, 45, 90" (split and trimmed as by
/// split_line), never empty. `field` names the option or field, `what` the numbers
/// ("numbers in degrees"): InputError(field, "", "expected comma-separated <what>, got '<cell>'")
/// for a cell that is not a finite number (an empty one too), and with strictly_ascending
/// "expected strictly ascending <what>; '<cell>' follows '<cell before>'".
[[nodiscard]] std::vector<double> parse_number_list(std::string_view text, const std::string& field,
                                                    Order order = Order::any, std::string_view what = "numbers");

/// A grid of positive values from "V,V,..." or "FROM:STEP:TO" (FROM, FROM+STEP, ... up to TO),
/// ascending and distinct, with at most `max_count` values: a range that would give more is
/// refused at once with the count it would give (docs/formats/limits.md). Errors name `field`.
[[nodiscard]] std::vector<double> parse_number_grid(std::string_view text, const std::string& field,
                                                    std::size_t max_count, std::string_view what = "numbers");

/// The most headings a heading list may give: the WAMIT reader's bound (docs/formats/limits.md).
inline constexpr std::size_t max_heading_count = 3600;

/// Wave headings in degrees from "H,H,..." or "FROM:STEP:TO", the one syntax of every command's
/// heading option (docs/formats.md, "Heading lists"): each in 0..360 deg, distinct as directions
/// (0 and 360 are the same heading), returned ascending, at most max_heading_count of them.
/// Errors name `field`.
[[nodiscard]] std::vector<double> parse_heading_grid(std::string_view text, const std::string& field);

/// Builds CSV text: header first, then rows. Numbers are written with up to 10 significant
/// digits; writing a NaN or an infinity throws std::logic_error (none may reach a report).
/// How numbers are written: every digit (10 significant, for other programs), or rounded to the
/// engineering precision of their column (docs/formats/study.md, "Precision"), for reading.
enum class Precision { full, engineering };
/// "engineering" or "full"; InputError(field) otherwise.
[[nodiscard]] Precision parse_precision(std::string_view text, const std::string& field);

/// The engineering precision of a column, from its name's unit suffix: "h" 0.1, "pct" 0.1, "m"
/// 0.01, "s" 0.01, "deg" 0.1, costs ("cost" in the name) 1, "interruptions" 0.01, "utilisation"
/// 0.001, probabilities ("probability" or "fraction" in the name) 6 significant digits; other
/// columns keep every digit. Returns the decimals (>= 0), or -6 for 6 significant digits, or
/// std::nullopt for every digit.
[[nodiscard]] std::optional<int> engineering_decimals(std::string_view column);

/// `value` as Writer writes it in `column` with `precision`.
[[nodiscard]] std::string format_number(double value, std::string_view column, Precision precision);

class Writer {
 public:
  explicit Writer(std::vector<std::string> header, Precision precision = Precision::full);
  Writer& cell(double value);
  Writer& cell(long long value);
  /// An empty cell when there is no value (a statistic that does not exist), else the value.
  Writer& cell(const std::optional<double>& value) { return value ? cell(*value) : cell(std::string_view()); }
  Writer& cell(int value) { return cell(static_cast<long long>(value)); }
  Writer& cell(std::size_t value) { return cell(static_cast<long long>(value)); }
  Writer& cell(std::string_view text);
  Writer& cell(const char* text) { return cell(std::string_view(text)); }
  Writer& cell(const std::string& text) { return cell(std::string_view(text)); }
  /// Ends the current row; throws std::logic_error if it has the wrong number of cells.
  void end_row();
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::size_t columns_;
  std::vector<std::optional<int>> decimals_;  ///< per column, with Precision::engineering
  std::size_t cells_in_row_ = 0;
  std::string text_;
};

/// Formats a double the way Writer does.
[[nodiscard]] std::string format_number(double value);

}  // namespace workability::csv
