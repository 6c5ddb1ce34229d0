#include "study/berthed_vessel.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "mooring/io/berth_reader.hpp"
#include "mooring/io/moored_ship.hpp"
#include "mooring/moored_response_grid.hpp"
#include "mooring/moored_run.hpp"

namespace workability::study {

std::vector<double> default_moored_periods(const std::vector<double>& need) {
  if (need.empty()) return {};
  const auto [lo, hi] = std::minmax_element(need.begin(), need.end());
  if (!(*hi > *lo)) return {*lo};
  const auto steps = static_cast<std::size_t>(std::ceil((*hi - *lo) / 1.0 - 1e-9));
  std::vector<double> out;
  for (std::size_t k = 0; k <= steps; ++k) out.push_back(*lo + (*hi - *lo) * static_cast<double>(k) / static_cast<double>(steps));
  return out;
}

void add_berthed_model(const VesselSpec& vs, const StudySpec& spec, const std::vector<double>& need,
                       const operability::CriteriaSet& set, VesselResponses& responses, const Progress& progress) {
  mooring::require_moored_criteria(set);
  const mooring::Berth berth = mooring::read_berth(vs.berth);
  for (const auto& c : set.criteria) {
    if (c.response == operability::Response::line_utilisation && berth.lines.empty())
      throw InputError(set.file, "criterion " + c.name, fmt::format("line-utilisation: berth {} ({}) has no lines", berth.name, vs.berth));
    if (c.response == operability::Response::fender_utilisation && berth.fenders.empty())
      throw InputError(set.file, "criterion " + c.name, fmt::format("fender-utilisation: berth {} ({}) has no fenders", berth.name, vs.berth));
  }
  const bool wamit = vs.source == VesselSource::wamit;
  const mooring::MooredShip ship =
      mooring::moored_ship(wamit ? vs.path : std::string(), wamit ? std::string() : vs.path,
                           mooring::database_headings(spec.heading_rad, spec.limits.spreading), berth, vs.berth, progress);
  mooring::MooredGridRequest r;
  r.headings_rad = spec.heading_rad;
  r.tz_s = spec.moored.tz_s.empty() ? default_moored_periods(need) : spec.moored.tz_s;
  r.hs_m = spec.moored.hs_m;
  r.duration_s = spec.moored.duration_h * 3600.0;
  r.seed = spec.moored.seed;
  r.second_order = spec.moored.second_order;
  r.check_points = spec.moored.check_points;
  r.spreading = spec.limits.spreading;
  auto grid = std::make_shared<const mooring::MooredResponseGrid>(mooring::moored_response_grid(ship.db, berth, r, progress));
  responses.notes.push_back(fmt::format("{}: at berth {} ({}), {:g} m of water, {} lines, {} fenders; ship: {}", vs.name,
                                        berth.name, vs.berth, berth.water_depth_m, berth.lines.size(), berth.fenders.size(),
                                        ship.source));
  for (const auto& n : grid->notes) responses.notes.push_back(vs.name + ": " + n);
  // The checks in the criteria's terms: the interpolation's error in each criterion's statistic
  // as a share of its limit.
  double worst = -1.0;
  std::string where;
  for (const auto& ch : grid->checks)
    for (const auto& c : set.criteria) {
      // A utilisation's check has dof -1 (lines) or -2 (fenders); a motion's its DOF.
      const bool line = c.response == operability::Response::line_utilisation ||
                        c.response == operability::Response::fender_utilisation;
      const int wanted = c.response == operability::Response::line_utilisation     ? -1
                         : c.response == operability::Response::fender_utilisation ? -2
                                                                                   : static_cast<int>(c.dof);
      if (ch.dof != wanted) continue;
      // Each statistic is proportional to the standard deviation: the statistic of the difference.
      const double difference = std::abs(ch.interpolated - ch.direct);
      const double e = (line ? difference : mooring::record_statistic(c.statistic.statistic, difference)) / c.stop_limit;
      if (e > worst) {
        worst = e;
        where = fmt::format("{} at Tz {:g} s, Hs {:g} m", c.name, ch.tz_s, ch.hs_m);
      }
    }
  if (worst >= 0.0)
    responses.notes.push_back(fmt::format("{}: the grid's interpolation error at its check points is at most {:.1f} % of a "
                                          "criterion's limit ({})",
                                          vs.name, 100.0 * worst, where));
  responses.notes.push_back(vs.name + ": every criterion from the time domain at the berth (its RAOs are the free-floating ship's, "
                                      "used for nothing else)");
  responses.models.insert(responses.models.begin(), mooring::moored_model(grid));
}

}  // namespace workability::study
