#include "climate/io/series_reader.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "core/toml_file.hpp"

namespace workability::climate::series {

const char* to_string(SeriesFormat f) { return f == SeriesFormat::ndbc ? "ndbc" : "csv"; }

SeriesFormat parse_series_format(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "ndbc") return SeriesFormat::ndbc;
  if (text == "csv") return SeriesFormat::csv;
  throw InputError(file, where, "expected ndbc or csv, got '" + text + "'");
}

SeriesColumns ndbc_columns() {
  SeriesColumns c;
  c.time = "";
  c.hs = "WVHT";
  c.tz = "APD";
  c.tp = "DPD";
  c.direction = "MWD";
  c.wind_speed = "WSPD";
  return c;
}

std::optional<double> ndbc_sentinel(const std::string& column) {
  // NDBC, "Missing data": fields are filled with 9s, as many as the field's width allows.
  static const std::map<std::string, double> table{
      {"WVHT", 99.0}, {"WSPD", 99.0}, {"GST", 99.0},   {"DPD", 99.0},   {"APD", 99.0},   {"VIS", 99.0}, {"TIDE", 99.0},
      {"WDIR", 999.0}, {"MWD", 999.0}, {"ATMP", 999.0}, {"WTMP", 999.0}, {"DEWP", 999.0}, {"PRES", 9999.0}};
  const auto it = table.find(column);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

namespace {

// What the two readers collect before the grid is built.
struct Records {
  std::vector<std::int64_t> time_s;
  std::vector<std::size_t> line;
  // In the order hs, tz, tp, direction, wind_speed, wind_direction; a column not read stays empty.
  std::array<Column, 6> values;
  std::array<bool, 6> read{};
};

constexpr std::array<const char*, 6> variable_names{"Hs", "Tz", "Tp", "direction", "wind speed", "wind direction"};

std::array<std::string, 6> names_of(const SeriesColumns& c) {
  return {c.hs, c.tz, c.tp, c.direction, c.wind_speed, c.wind_direction};
}

// Physical range check of one value, so that a unit slip or a foreign sentinel (-999) is an
// error naming the line rather than a silent statistic.
void check_range(const std::string& path, std::size_t line, const std::string& column, std::size_t variable, double v) {
  const bool ok = variable == 0   ? v >= 0.0 && v < 40.0
                  : variable <= 2 ? v > 0.0 && v < 60.0
                  : variable == 3 || variable == 5 ? v >= 0.0 && v <= 360.0
                                                   : v >= 0.0 && v < 150.0;
  if (!ok)
    throw InputError(path, fmt::format("line {}, column {}", line, column),
                     fmt::format("{} = {} is outside the physical range of {} (a unit slip or an unknown missing-value code?)",
                                 column, v, variable_names[variable]));
}

TimeSeries build_grid(const std::string& path, Records& r, const SeriesReadOptions& options) {
  if (r.time_s.size() < 2) throw InputError(path, "", fmt::format("expected at least two records, got {}", r.time_s.size()));
  for (std::size_t i = 1; i < r.time_s.size(); ++i)
    if (r.time_s[i] <= r.time_s[i - 1])
      throw InputError(path, fmt::format("line {}", r.line[i]),
                       fmt::format("time {} is not after the previous record's {} (records must be in time order, no duplicates)",
                                   format_utc(r.time_s[i]), format_utc(r.time_s[i - 1])));
  std::int64_t step = 0;
  if (options.step_s) {
    step = *options.step_s;
    if (step <= 0) throw InputError(path, "time step", "must be > 0");
  } else {
    std::map<std::int64_t, std::size_t> spacing;
    for (std::size_t i = 1; i < r.time_s.size(); ++i) ++spacing[r.time_s[i] - r.time_s[i - 1]];
    std::size_t best = 0;
    for (const auto& [d, count] : spacing)
      if (count > best) {
        best = count;
        step = d;
      }
  }
  TimeSeries s;
  s.source = path;
  s.start_s = r.time_s.front();
  s.step_s = step;
  const std::int64_t span = r.time_s.back() - r.time_s.front();
  if (static_cast<double>(span) / static_cast<double>(step) + 1.0 > static_cast<double>(max_series_slots))
    throw InputError(path, "time",
                     fmt::format("{} to {} at {:g} h steps is {:.4g} time steps, more than the {} a series may have",
                                 format_utc(r.time_s.front()), format_utc(r.time_s.back()),
                                 static_cast<double>(step) / 3600.0, static_cast<double>(span / step) + 1.0,
                                 max_series_slots));
  const auto slots = static_cast<std::size_t>(span / step) + 1;
  // The grid holds every slot from the first record to the last. A step that is far too small
  // for the records' span (a stray date far away, a 1 s spacing among hourly records) would
  // make it allocate far more than the records; a series with more than 99 % of its slots
  // missing is refused as well as one beyond the bound above.
  if (slots / 100 > r.time_s.size())
    throw InputError(path, "time step",
                     fmt::format("{} records from {} to {} on a {:g} h step would be {} slots, {} of them missing: check the "
                                 "dates and the time step", r.time_s.size(), format_utc(r.time_s.front()),
                                 format_utc(r.time_s.back()), static_cast<double>(step) / 3600.0, slots, slots - r.time_s.size()));
  s.absent_records = slots - r.time_s.size();
  std::array<Column*, 6> out{&s.hs_m, &s.tz_s, &s.tp_s, &s.direction_deg, &s.wind_speed_m_s, &s.wind_direction_deg};
  for (std::size_t v = 0; v < 6; ++v)
    if (r.read[v]) out[v]->assign(slots, std::nullopt);
  for (std::size_t i = 0; i < r.time_s.size(); ++i) {
    const std::int64_t offset = r.time_s[i] - s.start_s;
    if (offset % step != 0)
      throw InputError(path, fmt::format("line {}", r.line[i]),
                       fmt::format("time {} is not on the {:g} h grid that starts at {} (give the time step explicitly or "
                                   "clean the file)", format_utc(r.time_s[i]), static_cast<double>(step) / 3600.0,
                                   format_utc(s.start_s)));
    const auto slot = static_cast<std::size_t>(offset / step);
    for (std::size_t v = 0; v < 6; ++v)
      if (r.read[v]) (*out[v])[slot] = r.values[v][i];
  }
  const auto with_hs = std::count_if(s.hs_m.begin(), s.hs_m.end(), [](const auto& v) { return v.has_value(); });
  if (with_hs < 2)
    throw InputError(path, "column " + options.columns.hs,
                     fmt::format("{} of {} records have an Hs value: nothing to count (is every value a missing-value "
                                 "code?)", with_hs, r.time_s.size()));
  return s;
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  std::string cell;
  while (in >> cell) cells.push_back(cell);
  return cells;
}

}  // namespace

SeriesManifest read_series_manifest(const std::string& path) {
  const auto toml = TomlTable::read_file(path);
  toml.check_keys({"file", "format", "time_step_h", "time_column", "hs_column", "tz_column", "tp_column", "direction_column",
                   "wind_column", "wind_direction_column"});
  SeriesManifest m;
  m.file = toml.resolve(toml.string("file"));
  m.format = parse_series_format(toml.optional_string("format").value_or("csv"), path, "field " + toml.field("format"));
  if (m.format == SeriesFormat::ndbc) m.columns = ndbc_columns();
  auto set = [&](const char* key, std::string& field) {
    if (auto v = toml.optional_string(key)) field = *v == "none" ? std::string() : *v;
  };
  set("time_column", m.columns.time);
  set("hs_column", m.columns.hs);
  set("tz_column", m.columns.tz);
  set("tp_column", m.columns.tp);
  set("direction_column", m.columns.direction);
  set("wind_column", m.columns.wind_speed);
  set("wind_direction_column", m.columns.wind_direction);
  if (m.columns.hs.empty()) throw InputError(path, toml.field("hs_column"), "missing: name the Hs column of the data file");
  if (auto dt = toml.optional_number("time_step_h")) {
    if (!(*dt > 0.0)) throw InputError(path, toml.field("time_step_h"), "must be > 0 hours");
    m.step_s = std::llround(*dt * 3600.0);
  }
  return m;
}

TimeSeries read_ndbc(const std::string& path, const SeriesReadOptions& options) {
  std::istringstream in(read_text_file(path, "an NDBC file"));
  const SeriesColumns& columns = options.columns;
  if (columns.hs.empty()) throw InputError(path, "--hs-column", "the Hs column must be named");
  std::string text;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  std::optional<std::size_t> c_year, c_month, c_day, c_hour, c_minute;
  std::array<std::optional<std::size_t>, 6> c_value;
  std::array<std::optional<double>, 6> sentinel;
  const auto names = names_of(columns);
  Records r;
  while (std::getline(in, text)) {
    ++line_no;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (csv::trim(text).empty()) continue;
    if (header.empty()) {
      // The first line names the columns: "#YY  MM DD hh mm WDIR ..." (or "YYYY MM DD hh ...").
      header = split_whitespace(text[0] == '#' ? text.substr(1) : text);
      for (std::size_t j = 0; j < header.size(); ++j) {
        const std::string& h = header[j];
        if (h == "YY" || h == "YYYY") c_year = j;
        else if (h == "MM") c_month = j;
        else if (h == "DD") c_day = j;
        else if (h == "hh") c_hour = j;
        else if (h == "mm") c_minute = j;
      }
      if (!c_year || !c_month || !c_day || !c_hour)
        throw InputError(path, "line 1", "not an NDBC standard meteorological header: expected columns YY (or YYYY), MM, DD, hh");
      for (std::size_t v = 0; v < 6; ++v) {
        if (names[v].empty()) continue;
        for (std::size_t j = 0; j < header.size(); ++j)
          if (header[j] == names[v]) c_value[v] = j;
        if (!c_value[v])
          throw InputError(path, "line 1", fmt::format("no column '{}' for {}; the file has: {}", names[v], variable_names[v],
                                                       fmt::join(header, " ")));
        sentinel[v] = ndbc_sentinel(names[v]);
        r.read[v] = true;
      }
      continue;
    }
    if (text[0] == '#') continue;  // the units line
    const auto cells = split_whitespace(text);
    if (cells.size() != header.size())
      throw InputError(path, fmt::format("line {}", line_no),
                       fmt::format("expected {} fields as in the header, got {}", header.size(), cells.size()));
    auto integer = [&](std::size_t j) {
      const auto v = csv::to_number(cells[j]);
      // Dates and times are small: the bound keeps the conversion to int defined.
      if (!v || *v != std::floor(*v) || std::abs(*v) > 1e6)
        throw InputError(path, fmt::format("line {}, column {}", line_no, header[j]), "expected an integer, got '" + cells[j] + "'");
      return static_cast<int>(*v);
    };
    int year = integer(*c_year);
    if (year < 100) year += 1900;  // two-digit years of the oldest NDBC files
    const int month = integer(*c_month), day = integer(*c_day), hour = integer(*c_hour);
    const int minute = c_minute ? integer(*c_minute) : 0;
    const std::chrono::year_month_day ymd{std::chrono::year{year}, std::chrono::month{static_cast<unsigned>(month)},
                                          std::chrono::day{static_cast<unsigned>(day)}};
    if (month < 1 || day < 1 || !ymd.ok() || hour < 0 || hour > 23 || minute < 0 || minute > 59)
      throw InputError(path, fmt::format("line {}", line_no), fmt::format("impossible date {}-{}-{} {}:{}", year, month, day, hour, minute));
    r.time_s.push_back(utc_seconds(year, static_cast<unsigned>(month), static_cast<unsigned>(day), hour, minute, 0));
    r.line.push_back(line_no);
    for (std::size_t v = 0; v < 6; ++v) {
      if (!c_value[v]) continue;
      const std::size_t j = *c_value[v];
      const auto x = csv::to_number(cells[j]);
      if (!x) throw InputError(path, fmt::format("line {}, column {}", line_no, header[j]), "expected a number, got '" + cells[j] + "'");
      const bool missing = sentinel[v] ? std::abs(*x - *sentinel[v]) < 1e-9
                                       : (*x == 99.0 || *x == 999.0 || *x == 9999.0);
      if (missing) {
        r.values[v].push_back(std::nullopt);
      } else {
        check_range(path, line_no, header[j], v, *x);
        r.values[v].push_back(*x);
      }
    }
  }
  if (header.empty()) throw InputError(path, "", "the file is empty");
  return build_grid(path, r, options);
}

TimeSeries read_csv_series(const std::string& path, const SeriesReadOptions& options) {
  const SeriesColumns& columns = options.columns;
  if (columns.hs.empty()) throw InputError(path, "--hs-column", "the Hs column must be named");
  if (columns.time.empty()) throw InputError(path, "--time-column", "the time column must be named");
  const auto table = csv::read_file(path);
  const std::size_t c_time = table.column(columns.time);
  const auto names = names_of(columns);
  std::array<std::optional<std::size_t>, 6> c_value;
  Records r;
  for (std::size_t v = 0; v < 6; ++v)
    if (!names[v].empty()) {
      c_value[v] = table.column(names[v]);
      r.read[v] = true;
    }
  r.time_s.reserve(table.rows.size());
  for (const auto& row : table.rows) {
    const std::string& t = table.text(row, c_time);
    const auto time = parse_utc_time(t);
    if (!time)
      throw InputError(path, fmt::format("line {}, column {}", row.line, columns.time),
                       "expected a UTC time YYYY-MM-DD hh:mm[:ss], got '" + t + "'");
    r.time_s.push_back(*time);
    r.line.push_back(row.line);
    for (std::size_t v = 0; v < 6; ++v) {
      if (!c_value[v]) continue;
      const std::string& cell = table.text(row, *c_value[v]);
      // An empty cell or NaN is a missing value (counted in the gap report); any other text is an error.
      if (cell.empty() || cell == "nan" || cell == "NaN" || cell == "NA") {
        r.values[v].push_back(std::nullopt);
        continue;
      }
      const double x = table.number(row, *c_value[v]);
      check_range(path, row.line, names[v], v, x);
      r.values[v].push_back(x);
    }
  }
  return build_grid(path, r, options);
}

}  // namespace workability::climate::series
