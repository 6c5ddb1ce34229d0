#include "study/response_table_run.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"

namespace workability::study {

ResponseTableRun build_response_table(const ResponseTableRequest& r, const Progress& progress) {
  operability::CriteriaSet set = operability::read_criteria(r.criteria_file);
  const bool spread = r.options.spreading.kind != waves::SpreadingKind::long_crested;
  progress.say(fmt::format("response-table: responses of {} ...", r.vessel.name));
  // The responses at the grid's headings and at its check points' (roll is solved per heading).
  std::vector<double> headings = r.heading_rad;
  for (double h : operability::check_axis(r.heading_rad, r.check_points)) headings.push_back(h);
  std::sort(headings.begin(), headings.end());
  headings.erase(std::unique(headings.begin(), headings.end()), headings.end());
  const VesselResponses responses = vessel_responses(r.vessel, spread ? default_headings() : headings, spread);
  operability::resolve_points(set, responses.points);
  const operability::CriterionStatistics statistics(responses.raos, set, r.heading_rad, r.period_s, r.options,
                                                    responses.models, responses.sea_state_raos);
  progress.say(fmt::format("response-table: {} headings x {} periods x {} heights x {} criteria ...", r.heading_rad.size(),
                           r.period_s.size(), r.hs_m.size(), set.criteria.size()));
  ResponseTableRun out{operability::response_table(statistics, r.hs_m, r.check_points, r.threads), {}};
  out.provenance.vessel = r.vessel.path;
  out.provenance.criteria_file = r.criteria_file;
  out.provenance.notes = responses.notes;
  return out;
}

}  // namespace workability::study
