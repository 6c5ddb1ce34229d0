#include "forecast/forecast_run.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/content_digest.hpp"
#include "core/error.hpp"
#include "study/response_table_run.hpp"

namespace workability::forecast {

void check_table_inputs(const operability::StoredTable& t, const std::optional<study::VesselSpec>& vessel,
                        const std::optional<std::string>& criteria_file, std::vector<std::string>& notes) {
  const auto& p = t.provenance;
  if (criteria_file) {
    if (content_digest(*criteria_file) != p.criteria_digest)
      throw InputError(*criteria_file, "",
                       fmt::format("the table {} was built from the criteria '{}', whose content differs from this file's: "
                                   "build the table again with response-table", t.folder, p.criteria_file));
  } else {
    notes.push_back(fmt::format("the table's criteria were not checked (no --criteria): it was built from '{}'", p.criteria_file));
  }
  if (vessel) {
    if (study::vessel_digest(*vessel) != p.vessel_digest)
      throw InputError(vessel->path, "",
                       fmt::format("the table {} was built for the vessel '{}', whose files differ from these{}: build the "
                                   "table again with response-table", t.folder, p.vessel,
                                   vessel->berth.empty() ? " (a berthed ship's table needs --berth too)" : ""));
  } else {
    notes.push_back(fmt::format("the table's vessel was not checked (no --vessel): it was built for '{}'", p.vessel));
  }
}

ForecastOutput run_forecast(const ForecastRequest& r, const Progress& progress) {
  ForecastOutput out;
  const operability::StoredTable stored = operability::read_response_table(r.table_folder);
  check_table_inputs(stored, r.vessel, r.criteria_file, out.notes);
  for (const auto& n : stored.table.notes) out.notes.push_back(n);

  const climate::series::TimeSeries series = r.format == climate::series::SeriesFormat::ndbc
                                                 ? climate::series::read_ndbc(r.forecast_file, r.read)
                                                 : climate::series::read_csv_series(r.forecast_file, r.read);
  std::size_t first = 0, count = 0;
  if (r.start_s) {
    const std::int64_t offset = *r.start_s - series.start_s;
    if (offset < 0 || offset % series.step_s != 0 || static_cast<std::size_t>(offset / series.step_s) >= series.size())
      throw InputError("--start", "", fmt::format("{} is not a time step of the forecast ({} to {} every {:g} h)",
                                                  climate::series::format_utc(*r.start_s), climate::series::format_utc(series.start_s),
                                                  climate::series::format_utc(series.time_s(series.size() - 1)), series.time_step_h()));
    first = static_cast<std::size_t>(offset / series.step_s);
  }
  if (r.hours) {
    const double steps = *r.hours / series.time_step_h();
    if (!(steps >= 1.0) || std::abs(steps - std::round(steps)) > 1e-9)
      throw InputError("--hours", "", fmt::format("{:g} h is not a whole number (>= 1) of the forecast's {:g} h steps", *r.hours,
                                                  series.time_step_h()));
    // Compared as numbers before any conversion: a huge --hours must not wrap around.
    if (std::round(steps) > static_cast<double>(series.size() - first))
      throw InputError("--hours", "", fmt::format("{:g} h from {} runs past the forecast's last step {}", *r.hours,
                                                  climate::series::format_utc(series.time_s(first)),
                                                  climate::series::format_utc(series.time_s(series.size() - 1))));
    count = static_cast<std::size_t>(std::round(steps));
  }
  std::vector<ForecastSeaState> states = forecast_sea_states(series, first, count);
  if (r.site) {
    SiteSettings site = *r.site;
    site.shape = stored.table.shape;
    site.gamma = stored.table.gamma;
    if (!r.harbour_file.empty()) site.harbour = waves::read_harbour_table(r.harbour_file);
    states = at_site(states, stored.table.period_kind, site, r.forecast_file, out.notes);
    if (r.settings.heading.relative_deg)
      out.notes.push_back(fmt::format("the relative heading is fixed at {:g} deg: the site's refracted wave direction shapes its "
                                      "spectrum only", *r.settings.heading.relative_deg));
  } else if (!r.harbour_file.empty()) {
    throw InputError("--harbour-table", "", "a harbour table applies at a site: give --site-depth and --offshore-depth too");
  }
  progress.say(fmt::format("forecast: {} steps of {:g} h from {} against {}", states.size(), series.time_step_h(),
                           climate::series::format_utc(states.front().time_s), r.table_folder));
  out.run = forecast_operability(stored.table, states, series.step_s, r.settings);
  out.windows = workable_windows(out.run);
  if (!r.operation_file.empty()) {
    const operations::Operation op = operations::read_operation(r.operation_file);
    out.fits = window_step_fits(out.run, out.windows, op, out.notes);
  }
  out.title = fmt::format("{}: operability forecast from {} UTC", stored.provenance.vessel, climate::series::format_utc(states.front().time_s));
  for (const auto& n : out.run.notes) out.notes.push_back(n);
  return out;
}

ForecastCheckOutput run_forecast_check(const ForecastCheckRequest& r, const Progress& progress) {
  ForecastCheckOutput out;
  const operability::StoredTable stored = operability::read_response_table(r.table_folder);
  check_table_inputs(stored, r.vessel, r.criteria_file, out.notes);
  const climate::series::TimeSeries series = r.format == climate::series::SeriesFormat::ndbc
                                                 ? climate::series::read_ndbc(r.series_file, r.read)
                                                 : climate::series::read_csv_series(r.series_file, r.read);
  const std::vector<ForecastSeaState> states = forecast_sea_states(series, 0, 0, max_check_steps);
  progress.say(fmt::format("forecast-check: {} steps of {}, T_POP {:g} h, {} alphas ...", states.size(), r.series_file, r.t_pop_h,
                           r.alphas.size()));
  out.check = hindcast_check(stored.table, states, series.step_s, r.heading, r.t_pop_h, r.alphas, r.error, r.threads);
  for (const auto& n : out.check.notes) out.notes.push_back(n);
  return out;
}

}  // namespace workability::forecast
