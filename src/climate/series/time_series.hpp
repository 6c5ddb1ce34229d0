// Metocean time series on a regular time grid (docs/formats/time_series.md).
//
// A TimeSeries holds one slot per time step from the first to the last record, so that a
// missing record is visible as a missing slot and never closed up. Values that a file marks
// as missing (NDBC's 99 / 999 / 9999, an empty cell) and slots with no record are
// std::nullopt: nothing is interpolated. Times are UTC seconds since 1970-01-01.
//   gap_report()       what is missing: slots, records, Hs values, gaps (count, longest)
//   parse_utc_time()   "2000-01-01 00:00:00", "2000-01-01T00:00Z", "2000-01-01 00:00"
//   month_of() / year_of() / month_start_s()   calendar helpers (proleptic Gregorian, UTC)
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace workability::climate::series {

using Column = std::vector<std::optional<double>>;

struct TimeSeries {
  std::string source;          ///< the file it was read from, for messages and provenance
  std::int64_t start_s = 0;    ///< UTC time of slot 0 [s since 1970-01-01]
  std::int64_t step_s = 3600;  ///< the explicit time step [s], > 0
  std::size_t absent_records = 0;  ///< slots for which the file had no record at all
  Column hs_m;                 ///< significant wave height [m]; always size() slots
  Column tz_s;                 ///< zero-crossing (mean) period [s]; empty when not read
  Column tp_s;                 ///< peak period [s]; empty when not read
  Column direction_deg;        ///< mean wave direction, coming from, deg true; may be empty
  Column wind_speed_m_s;       ///< wind speed [m/s]; may be empty
  Column wind_direction_deg;   ///< wind direction, coming from, deg true; may be empty

  [[nodiscard]] std::size_t size() const { return hs_m.size(); }
  [[nodiscard]] double time_step_h() const { return static_cast<double>(step_s) / 3600.0; }
  [[nodiscard]] std::int64_t time_s(std::size_t slot) const { return start_s + static_cast<std::int64_t>(slot) * step_s; }
};

/// A run of consecutive slots with Hs missing.
struct Gap {
  std::size_t first_slot = 0;
  std::size_t slots = 0;
};

struct GapReport {
  std::size_t slots = 0;           ///< slots from the first to the last record
  std::size_t absent_records = 0;  ///< slots with no record in the file
  std::size_t missing_hs = 0;      ///< slots without an Hs value (absent or flagged missing)
  std::vector<Gap> gaps;           ///< every run of missing Hs, in time order
  [[nodiscard]] std::size_t longest_gap_slots() const;
  /// One line for notes.txt: "8359 slots of 1 h, 12 records absent, 41 without Hs in 14 gaps, longest 6 h from ...".
  [[nodiscard]] std::string summary(double time_step_h, std::int64_t start_s, std::int64_t step_s) const;
};

[[nodiscard]] GapReport gap_report(const TimeSeries& series);

/// Parses a UTC time; std::nullopt when the text is not one of the accepted forms
/// (YYYY-MM-DD[ T]hh:mm[:ss][Z] or YYYY-MM-DD) or names an impossible date.
[[nodiscard]] std::optional<std::int64_t> parse_utc_time(std::string_view text);
/// UTC seconds of a civil date and time (no range check beyond the calendar's).
[[nodiscard]] std::int64_t utc_seconds(int year, unsigned month, unsigned day, int hour, int minute, int second);
/// "2000-01-31 23:00" for reports.
[[nodiscard]] std::string format_utc(std::int64_t time_s);
[[nodiscard]] int year_of(std::int64_t time_s);
/// Calendar month 1..12.
[[nodiscard]] unsigned month_of(std::int64_t time_s);

}  // namespace workability::climate::series
