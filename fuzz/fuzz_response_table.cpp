// A response-table folder (read_response_table: manifest.toml and response_table.csv, the two
// parts of the input), then a 4-step forecast judged against it, as the forecast command runs
// it: every input gives a forecast or an InputError.
#include "forecast/forecast.hpp"
#include "fuzz_support.hpp"
#include "workability/io/response_table_csv.hpp"

namespace wf = workability::fuzz;
using namespace workability;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto dir = wf::sub_dir("table");
  const auto parts = wf::split_parts(wf::as_text(data, size), 2);
  wf::write_file(dir / "manifest.toml", parts[0]);
  wf::write_file(dir / "response_table.csv", parts[1]);
  wf::expect_value_or_input_error([&] {
    const operability::StoredTable t = operability::read_response_table(dir.string());
    std::vector<forecast::ForecastSeaState> sea;
    for (int i = 0; i < 4; ++i) sea.push_back({i * 3600, 0.5 + i, 8.0, 6.0, 45.0 * i, std::nullopt, std::nullopt, std::nullopt, std::string()});
    forecast::ForecastSettings settings;
    settings.heading.heading_deg_true = 0.0;
    const auto run = forecast::forecast_operability(t.table, sea, 3600, settings);
    (void)forecast::workable_windows(run);
  });
  return 0;
}
