#include "study/response_table_run.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "core/content_digest.hpp"
#include "core/error.hpp"
#include "study/berthed_vessel.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"

namespace workability::study {

std::string vessel_digest(const VesselSpec& vessel) {
  if (vessel.source != VesselSource::wamit) {
    if (vessel.berth.empty()) return content_digest(vessel.path);
    return fmt::format("{}+{}", content_digest(vessel.path), content_digest(vessel.berth));
  }
  // A WAMIT case is a prefix: the digest of its files that are there, in a fixed order.
  std::string all;
  for (const char* ext : {".1", ".2", ".3", ".4", ".hst", ".frc", ".mmx", ".out", ".gdf"})
    if (std::filesystem::is_regular_file(vessel.path + ext)) all += fmt::format("{}:{};", ext, content_digest(vessel.path + ext));
  return fnv1a_hex(all);
}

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
  VesselResponses berthed = responses;
  if (!r.vessel.berth.empty()) {
    // A ship at its berth: every criterion from time-domain runs on the table's own grid, so
    // that the table's values are the runs' statistics (docs/mooring.md).
    if (r.options.period_kind != waves::PeriodKind::tz)
      throw InputError("--tp", "", "a berthed ship's grid is on Tz: give the table's periods with --tz");
    StudySpec spec;
    spec.heading_rad = r.heading_rad;
    spec.limits = r.options;
    spec.moored.tz_s = r.period_s;
    spec.moored.hs_m = r.hs_m;
    spec.moored.duration_h = r.moored_duration_h;
    spec.moored.check_points = r.check_points;
    add_berthed_model(r.vessel, spec, r.period_s, set, berthed, progress);
  }
  const VesselResponses& used = r.vessel.berth.empty() ? responses : berthed;
  const operability::CriterionStatistics statistics(used.raos, set, r.heading_rad, r.period_s, r.options, used.models,
                                                    used.sea_state_raos);
  progress.say(fmt::format("response-table: {} headings x {} periods x {} heights x {} criteria ...", r.heading_rad.size(),
                           r.period_s.size(), r.hs_m.size(), set.criteria.size()));
  ResponseTableRun out{operability::response_table(statistics, r.hs_m, r.check_points, r.threads), {}};
  out.provenance.vessel = r.vessel.path;
  out.provenance.criteria_file = r.criteria_file;
  out.provenance.vessel_digest = vessel_digest(r.vessel);
  out.provenance.criteria_digest = content_digest(r.criteria_file);
  out.provenance.notes = used.notes;
  return out;
}

}  // namespace workability::study
