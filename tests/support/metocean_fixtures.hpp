// The team's hindcasts as the tests read them (../shared/data/metocean; docs/validation/*).
#pragma once

#include <string>

#include "climate/io/series_reader.hpp"
#include "test_support.hpp"

namespace workability::test {

inline const char* nora3_file = "metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";
inline const char* era5_file = "metocean/ERA5_lon109.94_lat15.51_20000101_20101231.csv";

/// NORA3 2000, southern North Sea: hourly Hs (hs), Tz as Tm02 (tm2) and Tp (tp).
inline climate::series::TimeSeries read_nora3() {
  climate::series::SeriesReadOptions o;
  o.columns.hs = "hs";
  o.columns.tz = "tm2";
  o.columns.tp = "tp";
  return climate::series::read_csv_series((shared_data() / nora3_file).string(), o);
}

/// ERA5 2000-2010, South China Sea: hourly Hs (swh) and Tp (pp1d).
inline climate::series::TimeSeries read_era5() {
  climate::series::SeriesReadOptions o;
  o.columns.hs = "swh";
  o.columns.tp = "pp1d";
  return climate::series::read_csv_series((shared_data() / era5_file).string(), o);
}

}  // namespace workability::test
