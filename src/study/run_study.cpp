#include "study/run_study.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "climate/io/climate_reader.hpp"
#include "core/degrees.hpp"
#include "core/error.hpp"
#include "operations/step_limits.hpp"
#include "study/berthed_vessel.hpp"
#include "study/limits_run.hpp"
#include "study/vessel_responses.hpp"
#include "workability/heading_policy.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/scatter_workability.hpp"

namespace workability::study {

namespace {


// The policy's scatter workability and which heading governed it.
void policy_on_scatter(const VesselSpec& vs, const StudySpec& spec, const climate::ScatterDiagram& scatter, VesselResult& vr) {
  PolicyResult& p = vr.policy;
  const operability::LimitTable& t = *vr.scatter_limits;
  if (p.policy == operability::HeadingPolicy::geographic) {
    vr.notes.push_back(vs.name + ": heading policy geographic: the scatter diagram has no wave directions, so no "
                       "workability_pct is given for the policy; job_workable_pct is the series' workable time");
    return;
  }
  for (const double h : spec.heading_rad) p.share_heading_deg.push_back(to_degrees(h));
  if (p.policy == operability::HeadingPolicy::fixed) {
    p.workability = vr.weighted_workability.back();
    p.share = spec.heading_weight;
  } else {
    const auto best = operability::best_heading_limits(t);
    p.workability = operability::scatter_workability(best.table, scatter, t.criteria.size()).front();
    p.share = operability::best_heading_shares(best, spec.heading_rad.size(), scatter);
  }
}

// The geographic policy's job: the limits at 0..180 deg (every relative heading can occur)
// followed along the series' wave directions.
HeadingJob geographic_job(const VesselSpec& vs, const StudySpec& spec, const JobClimate& jc, const VesselResponses& responses,
                          const operability::CriteriaSet& set, VesselResult& vr) {
  if (!jc.series || jc.series->direction_deg.empty())
    throw InputError(spec.file, "vessel " + vs.name + ", field heading_policy",
                     "geographic follows the wave direction step by step: climate " + jc.climate.name +
                         " has no series with wave directions (write it with climate-from-series --direction-column)");
  const auto table = operability::limiting_hs(responses.raos, set, default_headings(), job_limit_periods(jc), spec.limits,
                                              responses.models, responses.sea_state_raos);
  const auto geo = operability::geographic_step_limits(table, *jc.series, *vs.vessel_heading_deg_true,
                                                       jc.climate.folder + "/climate.toml");
  PolicyResult& p = vr.policy;
  p.share_heading_deg = {0.0, 45.0, 90.0, 135.0, 180.0};
  p.share.assign(p.share_heading_deg.size(), 0.0);
  double counted = 0.0;
  for (std::size_t t = 0; t < geo.relative_heading_rad.size(); ++t) {
    const double b = geo.relative_heading_rad[t];
    if (std::isnan(b) || std::isnan(geo.limits.stop_hs_m[t])) continue;
    p.share[static_cast<std::size_t>(std::lround(to_degrees(b) / 45.0))] += 1.0;
    counted += 1.0;
  }
  if (counted > 0.0)
    for (double& x : p.share) x /= counted;
  vr.notes.push_back(fmt::format("{}: heading policy geographic: vessel heading {:g} deg true; each step's relative heading "
                                 "from its wave direction (coming from, deg true), folded to 0..180 deg; limits linear "
                                 "between the headings 0, 15, ..., 180 deg", vs.name, *vs.vessel_heading_deg_true));
  return job_on_step_limits(spec.job, jc, geo.limits, operability::JobLimit{}, spec.file, vs.cost);
}

// Two vessels whose job limits agree at every heading have the same job rows: say why, so that
// a reader does not take equal rows for a fault (the criterion governing at the limit is one
// that the difference between the vessels does not touch).
void note_equal_job_limits(StudyResult& r) {
  for (std::size_t a = 0; a < r.vessels.size(); ++a)
    for (std::size_t b = a + 1; b < r.vessels.size(); ++b) {
      const auto& x = r.vessels[a].jobs;
      const auto& y = r.vessels[b].jobs;
      if (x.empty() || x.size() != y.size()) continue;
      bool same = true;
      std::string criteria;
      for (std::size_t ih = 0; ih < x.size(); ++ih) {
        same = same && !x[ih].unlimited && !y[ih].unlimited && std::abs(x[ih].limit.stop_hs_m - y[ih].limit.stop_hs_m) < 1e-9 &&
               std::abs(x[ih].limit.resume_hs_m - y[ih].limit.resume_hs_m) < 1e-9;
        if (criteria.find(x[ih].limit_criterion) == std::string::npos)
          criteria += (criteria.empty() ? "" : ", ") + x[ih].limit_criterion;
      }
      if (!same) continue;
      r.notes.push_back(fmt::format("{} and {} have the same job limits at every heading, so the same job durations: at the "
                                    "limit (Tz {:.1f} s and near) {} governs for both; where they differ (workability_pct, "
                                    "limiting_hs.csv) other criteria govern, at sea states above the job limit on this "
                                    "climate's Tz(Hs) relation (docs/method.md, \"Job limits\")",
                                    r.vessels[a].name, r.vessels[b].name, x.front().limit.stop_tz_s, criteria));
    }
}


}  // namespace

OperationResult vessel_operation(const OperationSpec& os, const operations::Operation& base, const JobClimate& oc,
                                 const std::string& vessel, const std::optional<operability::LimitTable>& vessel_limits,
                                 const std::string& study_file, const Progress& progress, std::vector<std::string>& notes) {
  OperationResult r;
  r.operation = base;
  if (vessel_limits)
    for (auto& n : operations::resolve_vessel_limits(r.operation, vessel, *vessel_limits, oc.climate.states, os.file))
      notes.push_back(std::move(n));
  const operations::OperationWeather weather =
      operations::weather_at_limits(oc.climate, operations::operation_limits(r.operation), !os.start_months.empty(),
                                    oc.series ? &*oc.series : nullptr);
  notes.push_back(fmt::format("{}: operation '{}': weather: {}", vessel, r.operation.name, weather.description));
  for (const auto& n : weather.notes) notes.push_back(fmt::format("{}: operation: {}", vessel, n));
  r.on = operations::on_states(r.operation, weather, os.file);
  operations::OperationRequest request;
  request.methods = os.methods;
  request.start_months = os.start_months;
  request.simulation.realisations = os.realisations;
  request.simulation.seed = os.seed;
  request.months_field = {study_file, "field operation.start_month"};
  request.method_field = {study_file, "field operation.method"};
  r.runs = operations::run_operation(r.on, weather, request, progress, os.file);
  for (const auto& run : r.runs)
    for (const auto& n : run.notes) notes.push_back(fmt::format("{}: operation: {}", vessel, n));
  return r;
}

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
  // The operation's table limits are the same for every vessel: looked up once.
  std::optional<operations::Operation> operation_base;
  if (spec.operation) {
    result.operation_climate = read_job_climate(spec.operation->climate, spec.file, "operation.climate");
    for (const auto& n : result.operation_climate->climate.notes) result.notes.push_back(n);
    for (const auto& a : spec.operation->operation.alpha_sources) result.notes.push_back("operation: " + a);
    operation_base = spec.operation->operation;
    for (auto& n : operations::resolve_table_limits(*operation_base, result.operation_climate->climate.states, spec.operation->file))
      result.notes.push_back(std::move(n));
  }
  const operability::CriteriaSet base_criteria = operability::read_criteria(spec.criteria_file);
  result.criteria = base_criteria;
  const bool spread = spec.limits.spreading.kind != waves::SpreadingKind::long_crested;

  for (const auto& vs : spec.vessels) {
    const auto t0 = std::chrono::steady_clock::now();
    progress.say(fmt::format("study: {}: responses ...", vs.name));
    const bool geographic = vs.heading_policy == operability::HeadingPolicy::geographic;
    VesselResponses responses = vessel_responses(vs, spec.heading_rad, spread || geographic);
    VesselResult vr;
    vr.name = vs.name;
    vr.cost = vs.cost;
    vr.policy.policy = vs.heading_policy;
    vr.policy.vessel_heading_deg_true = vs.vessel_heading_deg_true;
    vr.notes = responses.notes;
    operability::CriteriaSet set = base_criteria;
    operability::resolve_points(set, responses.points);
    if (!vs.berth.empty()) {
      // A berthed ship: its responses on a grid spanning every period the study asks for.
      std::vector<double> need;
      if (result.scatter_climate) need = result.scatter_climate->scatter->tz_centre_s;
      for (const JobClimate* c : {result.job_climate ? &*result.job_climate : nullptr,
                                  result.operation_climate ? &*result.operation_climate : nullptr})
        if (c) {
          const auto p = job_limit_periods(*c);
          need.insert(need.end(), p.begin(), p.end());
        }
      add_berthed_model(vs, spec, need, set, responses, progress);
      vr.notes = responses.notes;
    }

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
      policy_on_scatter(vs, spec, scatter, vr);
    }
    if (result.job_climate) {
      progress.say(fmt::format("study: {}: job durations ...", vs.name));
      const JobClimate& jc = *result.job_climate;
      vr.job_limits = operability::limiting_hs(responses.raos, set, spec.heading_rad, job_limit_periods(jc), spec.limits,
                                               responses.models, responses.sea_state_raos);
      vr.jobs = job_durations(spec.job, jc, *vr.job_limits, spec.file, vs.cost);
      switch (vs.heading_policy) {
        case operability::HeadingPolicy::fixed:
          vr.policy.job = vr.jobs.size() == 1 ? vr.jobs.front() : job_over_headings(vr.jobs, spec.heading_weight);
          break;
        case operability::HeadingPolicy::best: {
          const auto best = operability::best_heading_limits(*vr.job_limits);
          vr.policy.job = job_durations(spec.job, jc, best.table, spec.file, vs.cost).front();
          break;
        }
        case operability::HeadingPolicy::geographic:
          vr.policy.job = geographic_job(vs, spec, jc, responses, set, vr);
          break;
      }
      if (vs.heading_policy != operability::HeadingPolicy::fixed)
        for (const auto& n : vr.policy.job->weather.notes)
          vr.notes.push_back(fmt::format("{}: heading policy {}: {}", vs.name, operability::to_string(vs.heading_policy), n));
      for (const auto& hj : vr.jobs) {
        for (const auto& n : hj.weather.notes) vr.notes.push_back(fmt::format("{}: heading {:g} deg: {}", vs.name, to_degrees(hj.heading_rad), n));
        if (hj.unlimited)
          vr.notes.push_back(fmt::format("{}: heading {:g} deg: no criterion limits the job on {}: every state is workable",
                                         vs.name, to_degrees(hj.heading_rad), jc.climate.name));
      }
    }
    if (spec.operation) {
      progress.say(fmt::format("study: {}: operation ...", vs.name));
      const JobClimate& oc = *result.operation_climate;
      std::optional<operability::LimitTable> limits;
      if (operations::needs_vessel_limits(spec.operation->operation)) {
        // The job's table serves when the job and the operation share a climate.
        if (vr.job_limits && result.job_climate && result.job_climate->climate.folder == oc.climate.folder)
          limits = vr.job_limits;
        else
          limits = operability::limiting_hs(responses.raos, set, spec.heading_rad, job_limit_periods(oc), spec.limits,
                                            responses.models, responses.sea_state_raos);
      }
      vr.operation = vessel_operation(*spec.operation, *operation_base, oc, vs.name, limits, spec.file, progress, vr.notes);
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
  note_equal_job_limits(result);
  return result;
}

}  // namespace workability::study
