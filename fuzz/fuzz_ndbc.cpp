// An NDBC standard meteorological file (read_ndbc) with NDBC's column names, once with the
// step found from the records and once with 1 h given.
#include "climate/io/series_reader.hpp"
#include "fuzz_support.hpp"

namespace wf = workability::fuzz;
namespace series = workability::climate::series;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = (wf::temp_dir() / "buoy.dat").string();
  wf::write_file(path, wf::as_text(data, size));
  for (const std::optional<std::int64_t> step : {std::optional<std::int64_t>{}, std::optional<std::int64_t>{3600}}) {
    series::SeriesReadOptions options;
    options.columns = series::ndbc_columns();
    options.step_s = step;
    wf::expect_value_or_input_error([&] { (void)series::read_ndbc(path, options); });
  }
  return 0;
}
