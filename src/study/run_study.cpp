#include "study/run_study.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "climate/io/climate_reader.hpp"
#include "core/degrees.hpp"
#include "core/error.hpp"
#include "study/limits_run.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/scatter_workability.hpp"

namespace workability::study {

StudyResult run_study(const StudySpec& spec, const Progress& progress) {
  StudyResult result;
  result.spec = spec;
  if (!spec.scatter_climate.empty()) {
    result.scatter_climate = climate::read_climate(spec.scatter_climate);
    if (!result.scatter_climate->scatter)
      throw InputError(spec.file, "field scatter.climate", "climate " + spec.scatter_climate + " has no scatter diagram");
    for (const auto& n : result.scatter_climate->notes) result.notes.push_back(n);
  }
  if (!spec.job_climate.empty()) {
    result.job_climate = read_job_climate(spec.job_climate, spec.file);
    for (const auto& n : result.job_climate->climate.notes) result.notes.push_back(n);
    if (result.scatter_climate && result.scatter_climate->folder != result.job_climate->climate.folder)
      result.notes.push_back(fmt::format("workability_pct comes from the scatter diagram of {}, job durations from {}: two "
                                         "different climates (possibly different sites), so the two columns need not agree",
                                         result.scatter_climate->name, result.job_climate->climate.name));
  }
  const operability::CriteriaSet base_criteria = operability::read_criteria(spec.criteria_file);
  const bool spread = spec.limits.spreading.kind != waves::SpreadingKind::long_crested;

  for (const auto& vs : spec.vessels) {
    const auto t0 = std::chrono::steady_clock::now();
    progress.say(fmt::format("study: {}: responses ...", vs.name));
    VesselResponses responses = vessel_responses(vs, spec.heading_rad, spread);
    VesselResult vr;
    vr.name = vs.name;
    vr.notes = responses.notes;
    operability::CriteriaSet set = base_criteria;
    operability::resolve_points(set, responses.points);

    if (result.scatter_climate) {
      progress.say(fmt::format("study: {}: limiting Hs on the scatter diagram ...", vs.name));
      const auto& scatter = *result.scatter_climate->scatter;
      vr.scatter_limits = operability::limiting_hs(responses.raos, set, spec.heading_rad, scatter.tz_centre_s, spec.limits,
                                                   responses.models, responses.sea_state_raos);
      note_energy_outside(*vr.scatter_limits, vs.name, vr.notes);
      for (std::size_t ic = 0; ic <= set.criteria.size(); ++ic) {
        vr.workability.push_back(operability::scatter_workability(*vr.scatter_limits, scatter, ic));
        double w = 0.0;
        for (std::size_t ih = 0; ih < spec.heading_rad.size(); ++ih) w += spec.heading_weight[ih] * vr.workability.back()[ih];
        vr.weighted_workability.push_back(w);
      }
    }
    if (result.job_climate) {
      progress.say(fmt::format("study: {}: job durations ...", vs.name));
      const JobClimate& jc = *result.job_climate;
      vr.job_limits = operability::limiting_hs(responses.raos, set, spec.heading_rad, job_limit_periods(jc), spec.limits,
                                               responses.models, responses.sea_state_raos);
      vr.jobs = job_durations(spec.job, jc, *vr.job_limits, spec.file);
      for (const auto& hj : vr.jobs) {
        for (const auto& n : hj.weather.notes) vr.notes.push_back(fmt::format("{}: heading {:g} deg: {}", vs.name, to_degrees(hj.heading_rad), n));
        if (hj.unlimited)
          vr.notes.push_back(fmt::format("{}: heading {:g} deg: no criterion limits the job on {}: every state is workable",
                                         vs.name, to_degrees(hj.heading_rad), jc.climate.name));
      }
    }
    operability::LimitDiagnostics said;
    if (vr.scatter_limits) said.merge(vr.scatter_limits->diagnostics);
    if (vr.job_limits) said.merge(vr.job_limits->diagnostics);
    for (const auto& [kind, entry] : said.by_kind)
      vr.notes.push_back(fmt::format("{}: {} sea states evaluated gave this kind of message; the first: {}", vs.name,
                                     entry.first, entry.second));
    progress.say(fmt::format("study: {}: done in {:.2f} s", vs.name,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()));
    result.vessels.push_back(std::move(vr));
  }
  return result;
}

}  // namespace workability::study
