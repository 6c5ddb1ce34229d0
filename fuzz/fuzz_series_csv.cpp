// A time-series CSV (read_csv_series) with the column names of the shared NORA3 and ERA5
// files and of the tests, once with the step found from the records and once with 1 h given.
#include "climate/io/series_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;
namespace series = workability::climate::series;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "series.csv").string();
  static const std::vector<series::SeriesColumns> layouts = [] {
    series::SeriesColumns nora3;
    nora3.hs = "hs";
    nora3.tz = "tm2";
    nora3.tp = "tp";
    nora3.wind_speed = "wind_speed_10m";
    series::SeriesColumns era5;
    era5.hs = "swh";
    era5.tp = "pp1d";
    era5.direction = "mwd";
    return std::vector<series::SeriesColumns>{nora3, era5};
  }();
  wf::write_file(path, wf::as_text(data, size));
  for (const auto& columns : layouts)
    for (const std::optional<std::int64_t> step : {std::optional<std::int64_t>{}, std::optional<std::int64_t>{3600}}) {
      series::SeriesReadOptions options;
      options.columns = columns;
      options.step_s = step;
      wf::expect_value_or_input_error([&] { (void)series::read_csv_series(path, options); });
    }
  return 0;
}
