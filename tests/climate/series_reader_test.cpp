#include <gtest/gtest.h>

#include "climate/io/series_reader.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::climate::series;

namespace {

const char* nora3 = "metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";
const char* era5 = "metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";
const char* buoy = "metocean/buoy_44005_2012.dat";

SeriesReadOptions csv_options(const std::string& hs, const std::string& tz, const std::string& tp) {
  SeriesReadOptions o;
  o.columns.hs = hs;
  o.columns.tz = tz;
  o.columns.tp = tp;
  return o;
}


}  // namespace

TEST(SeriesReader, UtcTimesParseInTheAcceptedFormsAndRejectImpossibleDates) {
  EXPECT_EQ(parse_utc_time("1970-01-01 00:00:00"), 0);
  EXPECT_EQ(parse_utc_time("1970-01-02T01:00Z"), 86400 + 3600);
  EXPECT_EQ(parse_utc_time("2000-03-01"), 951868800);  // 2000 is a leap year: 11017 days
  EXPECT_FALSE(parse_utc_time("2001-02-29 00:00"));
  EXPECT_FALSE(parse_utc_time("2000-01-01 24:00"));
  EXPECT_FALSE(parse_utc_time("01/01/2000"));
  EXPECT_EQ(format_utc(*parse_utc_time("2012-12-14 05:50")), "2012-12-14 05:50");
  EXPECT_EQ(month_of(*parse_utc_time("2000-02-29 23:59")), 2u);
  EXPECT_EQ(year_of(*parse_utc_time("1999-12-31 23:00")), 1999);
}

TEST(SeriesReader, NdbcBuoy44005HasTwelveAbsentHoursAndTwentyNineMissingWaveHeights) {
  WORKABILITY_REQUIRE_SHARED(buoy);
  SeriesReadOptions o;
  o.columns = ndbc_columns();
  const TimeSeries s = read_ndbc((test::shared_data() / buoy).string(), o);
  EXPECT_EQ(s.step_s, 3600);
  EXPECT_EQ(format_utc(s.start_s), "2011-12-31 23:50");
  // 2011-12-31 23:50 to 2012-12-14 05:50 is 8359 hourly slots; the file has 8347 records.
  EXPECT_EQ(s.size(), 8359u);
  EXPECT_EQ(s.absent_records, 12u);
  const GapReport g = gap_report(s);
  EXPECT_EQ(g.missing_hs, 12u + 29u);  // absent hours + records with WVHT = 99.00
  EXPECT_GE(g.gaps.size(), 1u);
  std::size_t missing_mwd = 0;
  for (const auto& v : s.direction_deg) missing_mwd += !v;
  EXPECT_EQ(missing_mwd, s.size());  // MWD is 999 throughout this file
  EXPECT_DOUBLE_EQ(*s.hs_m[0], 0.92);
  EXPECT_DOUBLE_EQ(*s.tz_s[0], 4.88);
  EXPECT_DOUBLE_EQ(*s.tp_s[0], 5.56);
}

TEST(SeriesReader, NdbcSentinelsArePerColumn) {
  const auto dir = test::temporary_folder("ndbc_sentinels");
  // MWD = 99 is a valid direction (only 999 is missing); WVHT = 99.00 is missing.
  const auto path = test::write_file(dir / "b.txt",
                                     "#YY  MM DD hh mm WDIR WSPD GST  WVHT   DPD   APD MWD   PRES\n"
                                     "#yr  mo dy hr mn degT m/s  m/s     m   sec   sec degT   hPa\n"
                                     "2012 01 01 00 00 316  4.8  6.0  1.20  9.00  5.00  99 1008.1\n"
                                     "2012 01 01 01 00 316  4.8  6.0 99.00 99.00 99.00 999 9999.0\n"
                                     "2012 01 01 03 00 316 99.0  6.0  1.40  9.00  5.00 180 1008.1\n");
  SeriesReadOptions o;
  o.columns = ndbc_columns();
  const TimeSeries s = read_ndbc(path.string(), o);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.absent_records, 1u);
  EXPECT_DOUBLE_EQ(*s.direction_deg[0], 99.0);
  EXPECT_FALSE(s.hs_m[1]);
  EXPECT_FALSE(s.direction_deg[1]);
  EXPECT_FALSE(s.hs_m[2]);  // absent record
  EXPECT_FALSE(s.wind_speed_m_s[3]);
  EXPECT_DOUBLE_EQ(*s.hs_m[3], 1.4);
  const GapReport g = gap_report(s);
  ASSERT_EQ(g.gaps.size(), 1u);
  EXPECT_EQ(g.gaps[0].first_slot, 1u);
  EXPECT_EQ(g.longest_gap_slots(), 2u);
  EXPECT_EQ(ndbc_sentinel("PRES"), 9999.0);
  EXPECT_EQ(ndbc_sentinel("MWD"), 999.0);
}

TEST(SeriesReader, NdbcBadInputNamesFileLineAndField) {
  const auto dir = test::temporary_folder("ndbc_bad");
  const std::string head = "#YY  MM DD hh mm WVHT\n";
  SeriesReadOptions o;
  o.columns.hs = "WVHT";
  const auto off_grid = test::write_file(dir / "a.txt", head + "2012 01 01 00 00 1.0\n2012 01 01 01 00 1.0\n2012 01 01 02 00 1.0\n"
                                                         "2012 01 01 02 30 1.0\n2012 01 01 04 00 1.0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_ndbc(off_grid.string(), o); }),
            off_grid.string() + ": line 5: time 2012-01-01 02:30 is not on the 1 h grid that starts at 2012-01-01 00:00 "
                                "(give the time step explicitly or clean the file)");
  const auto backwards = test::write_file(dir / "b.txt", head + "2012 01 01 01 00 1.0\n2012 01 01 00 00 1.0\n");
  EXPECT_NE(test::input_error_message([&] { (void)read_ndbc(backwards.string(), o); }).find("line 3: time 2012-01-01 00:00 is not after"), std::string::npos);
  const auto negative = test::write_file(dir / "c.txt", head + "2012 01 01 00 00 -9.0\n2012 01 01 01 00 1.0\n");
  EXPECT_NE(test::input_error_message([&] { (void)read_ndbc(negative.string(), o); }).find("line 2, column WVHT: WVHT = -9 is outside"), std::string::npos);
  o.columns.hs = "HS";
  EXPECT_NE(test::input_error_message([&] { (void)read_ndbc(negative.string(), o); }).find("no column 'HS' for Hs"), std::string::npos);
}

TEST(SeriesReader, Nora3SouthernNorthSea2000Has8784HourlyRowsWithoutGaps) {
  WORKABILITY_REQUIRE_SHARED(nora3);
  const TimeSeries s = read_csv_series((test::shared_data() / nora3).string(), csv_options("hs", "tm2", "tp"));
  EXPECT_EQ(s.size(), 8784u);
  EXPECT_EQ(s.step_s, 3600);
  EXPECT_EQ(format_utc(s.start_s), "2000-01-01 00:00");
  EXPECT_EQ(gap_report(s).missing_hs, 0u);
  EXPECT_EQ(s.absent_records, 0u);
  EXPECT_DOUBLE_EQ(*s.hs_m[0], 0.79);
  EXPECT_DOUBLE_EQ(*s.tz_s[1], 2.89);
  EXPECT_DOUBLE_EQ(*s.tp_s[1], 3.91);
}

TEST(SeriesReader, Nora3WindSpeedAndDirectionAreReadWhenNamed) {
  WORKABILITY_REQUIRE_SHARED(nora3);
  SeriesReadOptions o = csv_options("hs", "", "tp");
  o.columns.wind_speed = "wind_speed_10m";
  o.columns.wind_direction = "wind_direction_10m";
  const TimeSeries s = read_csv_series((test::shared_data() / nora3).string(), o);
  // The file's first two rows: 8.27 m/s from 232.1 deg, 7.99 m/s from 236.0 deg.
  EXPECT_DOUBLE_EQ(*s.wind_speed_m_s[0], 8.27);
  EXPECT_DOUBLE_EQ(*s.wind_direction_deg[0], 232.1);
  EXPECT_DOUBLE_EQ(*s.wind_direction_deg[1], 236.0);
  // Not named: not read.
  EXPECT_TRUE(read_csv_series((test::shared_data() / nora3).string(), csv_options("hs", "", "tp")).wind_direction_deg.empty());
}

TEST(SeriesReader, Era5SouthChinaSeaHas96432HourlyRowsWithoutGaps) {
  WORKABILITY_REQUIRE_SHARED(era5);
  SeriesReadOptions o = csv_options("swh", "", "pp1d");
  o.columns.direction = "mwd";
  const TimeSeries s = read_csv_series((test::shared_data() / era5).string(), o);
  EXPECT_EQ(s.size(), 96432u);
  EXPECT_EQ(gap_report(s).missing_hs, 0u);
  EXPECT_TRUE(s.tz_s.empty());
  EXPECT_DOUBLE_EQ(*s.hs_m[0], 1.33);
  EXPECT_DOUBLE_EQ(*s.tp_s[0], 7.27);
  EXPECT_DOUBLE_EQ(*s.direction_deg.back(), 56.76);
  EXPECT_EQ(format_utc(s.time_s(s.size() - 1)), "2010-12-31 23:00");
}

TEST(SeriesReader, CsvMissingCellsAreGapsAndTextIsAnError) {
  const auto dir = test::temporary_folder("csv_series");
  const auto good = test::write_file(dir / "a.csv", "# comment\ntime,hs\n2000-01-01 00:00,1.0\n2000-01-01 01:00,\n"
                                                    "2000-01-01 02:00,NaN\n2000-01-01 04:00,2.0\n");
  SeriesReadOptions o;
  o.columns.hs = "hs";
  const TimeSeries s = read_csv_series(good.string(), o);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s.absent_records, 1u);
  const GapReport g = gap_report(s);
  EXPECT_EQ(g.missing_hs, 3u);
  ASSERT_EQ(g.gaps.size(), 1u);
  EXPECT_EQ(g.gaps[0].slots, 3u);
  const auto bad = test::write_file(dir / "b.csv", "time,hs\n2000-01-01 00:00,1.0\n2000-01-01 01:00,calm\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_csv_series(bad.string(), o); }),
            bad.string() + ": line 3, column hs: expected a finite number, got 'calm'");
  const auto bad_time = test::write_file(dir / "c.csv", "time,hs\n2000-01-01 00:00,1.0\n01/01/2000 01:00,1.0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_csv_series(bad_time.string(), o); }),
            bad_time.string() + ": line 3, column time: expected a UTC time YYYY-MM-DD hh:mm[:ss], got '01/01/2000 01:00'");
}

TEST(SeriesManifest, NamesTheFileFormatAndColumnsAndRejectsUnknownKeys) {
  const auto dir = test::temporary_folder("series_manifest");
  test::write_file(dir / "data/site.csv", "time,swh,pp1d\n2000-01-01 00:00,1.0,7\n2000-01-01 01:00,1.2,7.5\n");
  const auto good = test::write_file(dir / "site.toml", "file = \"data/site.csv\"\nhs_column = \"swh\"\ntp_column = \"pp1d\"\n");
  const SeriesManifest m = read_series_manifest(good.string());
  EXPECT_EQ(m.format, SeriesFormat::csv);
  EXPECT_EQ(m.columns.time, "time");
  EXPECT_EQ(m.columns.tp, "pp1d");
  SeriesReadOptions o;
  o.columns = m.columns;
  const TimeSeries s = read_csv_series(m.file, o);
  EXPECT_DOUBLE_EQ(*s.tp_s[1], 7.5);
  const auto ndbc = test::write_file(dir / "buoy.toml", "file = \"b.txt\"\nformat = \"ndbc\"\ntz_column = \"none\"\n");
  const SeriesManifest b = read_series_manifest(ndbc.string());
  EXPECT_EQ(b.columns.hs, "WVHT");
  EXPECT_TRUE(b.columns.tz.empty());
  const auto bad = test::write_file(dir / "bad.toml", "file = \"data/site.csv\"\nhs = \"swh\"\n");
  EXPECT_NE(test::input_error_message([&] { (void)read_series_manifest(bad.string()); }).find("hs"), std::string::npos);
  EXPECT_THROW((void)read_series_manifest(bad.string()), InputError);
}

// Hostile input (fuzz/): a date far from the others, or a date field too large for an int, is
// an InputError naming the file before anything is allocated or converted.
TEST(SeriesReader, AbsurdSpansAndDatesAreInputErrors) {
  const auto dir = test::temporary_folder("series_hostile");
  // Three records, two of them a second apart: a 1 s step from 1900 to 2100.
  const auto csv = test::write_file(dir / "span.csv", "time,hs\n1900-01-01 00:00:00,1\n1900-01-01 00:00:01,1\n2100-01-01 00:00:00,1\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_csv_series(csv.string(), csv_options("hs", "", "")); }),
            csv.string() + ": time: 1900-01-01 00:00 to 2100-01-01 00:00 at 0.000277778 h steps is 6.311e+09 time steps, "
                           "more than the 10000000 a series may have");
  // Within the bound but nearly all missing: an hourly grid of a year with three records.
  const auto sparse = test::write_file(dir / "sparse.csv", "time,hs\n2000-01-01 00:00,1\n2000-01-01 01:00,1\n2000-12-31 00:00,1\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_csv_series(sparse.string(), csv_options("hs", "", "")); }),
            sparse.string() + ": time step: 3 records from 2000-01-01 00:00 to 2000-12-31 00:00 on a 1 h step would be "
                              "8761 slots, 8758 of them missing: check the dates and the time step");
  SeriesReadOptions o;
  o.columns.hs = "WVHT";
  const auto year = test::write_file(dir / "year.txt", "#YY  MM DD hh mm WVHT\n1e20 01 01 00 00 1.0\n");
  EXPECT_EQ(test::input_error_message([&] { (void)read_ndbc(year.string(), o); }),
            year.string() + ": line 2, column YY: expected an integer, got '1e20'");
}
