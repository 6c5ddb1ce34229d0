#include "study/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "core/toml_file.hpp"

namespace workability::study {

const char* to_string(RankBy r) {
  switch (r) {
    case RankBy::mean_duration: return "mean-duration";
    case RankBy::p90_duration: return "p90-duration";
    case RankBy::mean_cost: return "mean-cost";
    case RankBy::p90_cost: return "p90-cost";
  }
  return "?";
}

bool ranks_by_cost(RankBy r) { return r == RankBy::mean_cost || r == RankBy::p90_cost; }

namespace {

// A start_month field as text: one month (1..12 or "mar"), a list of them, or "all".
std::string start_months_text(const TomlTable& t) {
  try {
    return t.string("start_month");
  } catch (const InputError&) {
    std::string months;
    try {
      for (double m : t.numbers("start_month")) months += (months.empty() ? "" : ",") + fmt::format("{:g}", m);
    } catch (const InputError&) {
      months = std::to_string(t.integer("start_month"));
    }
    return months;
  }
}

RankBy parse_rank_by(const std::string& text, const std::string& file) {
  for (RankBy r : {RankBy::mean_duration, RankBy::p90_duration, RankBy::mean_cost, RankBy::p90_cost})
    if (text == to_string(r)) return r;
  throw InputError(file, "field rank_by", "expected mean-duration, p90-duration, mean-cost or p90-cost, got '" + text + "'");
}

// [vessel.cost] (docs/formats/study.md, "Costs").
jobs::CostRates read_cost(const TomlTable& c, const std::string& path) {
  c.check_keys({"day_rate", "mobilisation", "demobilisation", "standby_rate", "cost_per_interruption"});
  jobs::CostRates r;
  r.day_rate = c.number("day_rate");
  r.mobilisation = c.optional_number("mobilisation").value_or(0.0);
  r.demobilisation = c.optional_number("demobilisation").value_or(0.0);
  r.standby_rate = c.optional_number("standby_rate");
  r.per_interruption = c.optional_number("cost_per_interruption").value_or(0.0);
  const auto errors = jobs::validate(r);
  if (!errors.empty()) {
    const std::string& e = errors.front();
    const std::string key = e.substr(0, e.find(' '));
    throw InputError(path, "field " + c.field(key), e);
  }
  return r;
}

// heading_policy and vessel_heading_deg of the study or of one vessel.
void read_heading_policy(const TomlTable& t, const std::string& path, operability::HeadingPolicy& policy,
                         std::optional<double>& vessel_heading) {
  if (auto p = t.optional_string("heading_policy"))
    policy = operability::parse_heading_policy(*p, path, "field " + t.field("heading_policy"));
  if (auto h = t.optional_number("vessel_heading_deg")) {
    if (*h < 0.0 || *h >= 360.0)
      throw InputError(path, "field " + t.field("vessel_heading_deg"), fmt::format("{:g} deg outside 0..360 (compass, deg true)", *h));
    vessel_heading = *h;
  }
  if (policy == operability::HeadingPolicy::geographic && !vessel_heading)
    throw InputError(path, "field " + t.field("vessel_heading_deg"),
                     "heading_policy = \"geographic\" needs the vessel's heading over ground, vessel_heading_deg [deg true]");
}

}  // namespace

StudySpec read_study(const std::string& path) {
  const auto t = TomlTable::read_file(path);
  t.check_keys({"name", "description", "criteria", "headings_deg", "heading_weights", "heading_policy", "vessel_heading_deg",
                "rank_by", "currency", "spectrum", "vessel", "scatter", "job", "operation", "moored"});
  StudySpec s;
  s.file = path;
  s.name = checked_file_name(t.string("name"), path, "field name");
  s.description = t.optional_string("description").value_or("");
  s.criteria_file = t.resolve(t.string("criteria"));
  for (double h : t.numbers("headings_deg")) {
    if (h < 0.0 || h > 360.0) throw InputError(path, "field headings_deg", fmt::format("heading {} deg outside 0..360", h));
    for (const double other : s.heading_rad)
      if (std::abs(other - h * std::numbers::pi / 180.0) < 1e-9)
        throw InputError(path, "field headings_deg", fmt::format("heading {} deg is given twice", h));
    s.heading_rad.push_back(h * std::numbers::pi / 180.0);
  }
  if (s.heading_rad.empty()) throw InputError(path, "field headings_deg", "at least one heading is needed");
  if (t.contains("heading_weights")) {
    s.heading_weight = t.numbers("heading_weights");
    if (s.heading_weight.size() != s.heading_rad.size())
      throw InputError(path, "field heading_weights", fmt::format("expected {} weights (one per heading), got {}",
                                                                  s.heading_rad.size(), s.heading_weight.size()));
    double sum = 0.0;
    for (double w : s.heading_weight) {
      if (w < 0.0) throw InputError(path, "field heading_weights", "negative weight");
      sum += w;
    }
    if (std::abs(sum - 1.0) > 0.002)
      throw InputError(path, "field heading_weights", fmt::format("weights sum to {:.6g}, expected 1 within 0.002", sum));
    for (double& w : s.heading_weight) w /= sum;
  } else {
    s.heading_weight.assign(s.heading_rad.size(), 1.0 / static_cast<double>(s.heading_rad.size()));
  }
  if (auto sp = t.optional_table("spectrum")) {
    sp->check_keys({"shape", "gamma", "spreading", "spreading_exponent"});
    if (auto shape = sp->optional_string("shape")) s.limits.shape = waves::parse_spectrum_shape(*shape, path, "field spectrum.shape");
    if (auto g = sp->optional_number("gamma")) {
      if (s.limits.shape != waves::SpectrumShape::jonswap)
        throw InputError(path, "field " + sp->field("gamma"), "applies to shape = \"jonswap\" only");
      s.limits.gamma = *g;
    }
    if (auto k = sp->optional_string("spreading")) s.limits.spreading.kind = waves::parse_spreading_kind(*k, path, "field spectrum.spreading");
    if (auto e = sp->optional_number("spreading_exponent")) s.limits.spreading.exponent = *e;
  }
  throw_if_invalid(operability::validate(s.limits), path, "spectrum");
  operability::HeadingPolicy study_policy = operability::HeadingPolicy::fixed;
  std::optional<double> study_vessel_heading;
  read_heading_policy(t, path, study_policy, study_vessel_heading);
  if (auto c = t.optional_string("currency")) {
    if (c->empty() || c->size() > 8 || c->find_first_of(",\"<>&\n\r") != std::string::npos)
      throw InputError(path, "field currency", "expected a short label such as EUR or USD (1..8 characters, no , \" < > &)");
    s.currency = *c;
  }
  for (const auto& v : t.tables("vessel")) {
    v.check_keys({"name", "folder", "raos", "wamit", "capytaine", "points_from", "hydrodynamics", "heading_policy",
                  "vessel_heading_deg", "cost", "dp_power_case", "berth", "water_depth_m"});
    VesselSpec vs;
    vs.heading_policy = study_policy;
    vs.vessel_heading_deg_true = study_vessel_heading;
    read_heading_policy(v, path, vs.heading_policy, vs.vessel_heading_deg_true);
    if (auto c = v.optional_table("cost")) vs.cost = read_cost(*c, path);
    vs.name = checked_file_name(v.string("name"), path, "field " + v.field("name"));
    for (const auto& other : s.vessels)
      if (other.name == vs.name)
        throw InputError(path, "field " + v.field("name"), "vessel '" + vs.name + "' is named twice: each vessel's results go to a folder of its name");
    int given = 0;
    if (auto f = v.optional_string("folder")) { vs.source = VesselSource::vessel_folder; vs.path = v.resolve(*f); ++given; }
    if (auto f = v.optional_string("raos")) { vs.source = VesselSource::raos_csv; vs.path = v.resolve(*f); ++given; }
    if (auto f = v.optional_string("wamit")) { vs.source = VesselSource::wamit; vs.path = v.resolve(*f); ++given; }
    if (auto f = v.optional_string("capytaine")) { vs.source = VesselSource::capytaine; vs.path = v.resolve(*f); ++given; }
    if (given != 1) throw InputError(path, "vessel " + vs.name, "give exactly one of folder, raos, wamit or capytaine");
    if (auto p = v.optional_string("points_from")) vs.points_from = v.resolve(*p);
    if (auto h = v.optional_string("hydrodynamics")) {
      if (vs.source != VesselSource::vessel_folder)
        throw InputError(path, "field " + v.field("hydrodynamics"), "only a vessel folder has hydrodynamics to choose");
      vs.hydrodynamics = hydro::parse_hydrodynamic_method(*h, path, "field " + v.field("hydrodynamics"));
    }
    if (v.contains("water_depth_m")) {
      if (vs.source != VesselSource::vessel_folder)
        throw InputError(path, "field " + v.field("water_depth_m"), "only a vessel folder's hydrodynamics are solved here; a "
                                                                   "database brings its own depth");
      const double d = v.number("water_depth_m");
      if (!(d > 0.0) || !std::isfinite(d))
        throw InputError(path, "field " + v.field("water_depth_m"), fmt::format("{} m: must be a positive depth", d));
      vs.water_depth_m = d;
      vs.water_depth_source = path + ": field " + v.field("water_depth_m");
    }
    if (auto pc = v.optional_string("dp_power_case")) {
      if (vs.source != VesselSource::vessel_folder)
        throw InputError(path, "field " + v.field("dp_power_case"), "only a vessel folder has thrusters");
      vs.dp_power_case = *pc;
    }
    if (auto b = v.optional_string("berth")) {
      // A berthed ship: its motions come from the time domain, for long-crested
      // Pierson-Moskowitz seas at the study's own headings (docs/formats/study.md, "Berthed vessels").
      if (vs.source != VesselSource::vessel_folder && vs.source != VesselSource::wamit)
        throw InputError(path, "field " + v.field("berth"), "a berthed vessel needs a vessel folder or a WAMIT case");
      if (vs.heading_policy == operability::HeadingPolicy::geographic)
        throw InputError(path, "field " + v.field("berth"), "a berthed ship lies at its quay: heading_policy cannot be geographic");
      if (vs.hydrodynamics)
        throw InputError(path, "field " + v.field("hydrodynamics"),
                         "a berthed vessel takes its folder's own [hydrodynamics] method (the berth's runs read the folder)");
      if (vs.water_depth_m)
        throw InputError(path, "field " + v.field("water_depth_m"), "a berthed vessel lies in its berth's water depth");
      if (s.limits.shape != waves::SpectrumShape::pierson_moskowitz)
        throw InputError(path, "field " + v.field("berth"),
                         "the berth's time-domain grid is of Pierson-Moskowitz seas: [spectrum] must be shape = "
                         "\"pierson-moskowitz\"");
      vs.berth = v.resolve(*b);
    }
    s.vessels.push_back(vs);
  }
  if (s.vessels.empty()) throw InputError(path, "vessel", "no [[vessel]] entries");
  if (auto m = t.optional_table("moored")) {
    if (std::none_of(s.vessels.begin(), s.vessels.end(), [](const VesselSpec& v) { return !v.berth.empty(); }))
      throw InputError(path, "field moored", "[moored] is the grid of berthed vessels, and no [[vessel]] has a berth");
    m->check_keys({"tz_s", "hs_m", "duration_h", "seed", "second_order", "check_points"});
    auto ascending = [&](const char* key) {
      const std::vector<double> v = m->numbers(key);
      if (v.empty() || v.size() > 50)
        throw InputError(path, "field " + m->field(key), fmt::format("{} values; give 1 to 50", v.size()));
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!(v[i] > 0.0) || (i > 0 && !(v[i] > v[i - 1])))
          throw InputError(path, "field " + m->field(key), fmt::format("must be positive and ascending: {:g} at position {}", v[i], i + 1));
      return v;
    };
    if (m->contains("tz_s")) s.moored.tz_s = ascending("tz_s");
    if (m->contains("hs_m")) s.moored.hs_m = ascending("hs_m");
    if (auto d = m->optional_number("duration_h")) {
      if (!(*d >= 0.05 && *d <= 6.0)) throw InputError(path, "field " + m->field("duration_h"), fmt::format("{:g} h; give 0.05 to 6", *d));
      s.moored.duration_h = *d;
    }
    if (auto sd = m->optional_integer("seed")) {
      if (*sd < 0 || *sd > 4294967295LL) throw InputError(path, "field " + m->field("seed"), "must be 0 to 4294967295");
      s.moored.seed = static_cast<unsigned>(*sd);
    }
    if (auto so = m->optional_boolean("second_order")) s.moored.second_order = *so;
    if (auto cp = m->optional_integer("check_points")) {
      if (*cp < 0 || *cp > 50) throw InputError(path, "field " + m->field("check_points"), "must be 0 to 50");
      s.moored.check_points = static_cast<std::size_t>(*cp);
    }
  }
  if (auto sc = t.optional_table("scatter")) {
    sc->check_keys({"climate"});
    s.scatter_climate = sc->resolve(sc->string("climate"));
  }
  if (auto j = t.optional_table("job")) {
    j->check_keys({"climate", "hours", "penalty", "method", "start_month", "realisations", "seed"});
    s.job_climate = j->resolve(j->string("climate"));
    s.job.model.work_h = j->number("hours");
    if (!(s.job.model.work_h > 0.0)) throw InputError(path, "field job.hours", "must be > 0 hours");
    const auto penalty = jobs::parse_penalty(j->optional_string("penalty").value_or("none"), path, "field job.penalty");
    s.job.model.penalty = penalty.kind;
    s.job.model.penalty_h = penalty.hours;
    s.job.methods = jobs::parse_job_methods(j->optional_string("method").value_or("exact"), path, "field job.method");
    if (j->contains("start_month")) s.job.start_months = jobs::parse_start_months(start_months_text(*j), path, "field job.start_month");
    if (auto r = j->optional_integer("realisations")) {
      if (*r < 1 || *r > 100'000'000) throw InputError(path, "field job.realisations", "must be 1 .. 100000000");
      s.job.realisations = static_cast<std::size_t>(*r);
    }
    if (auto seed = j->optional_integer("seed")) s.job.seed = static_cast<std::uint64_t>(*seed);
  }
  if (auto o = t.optional_table("operation")) {
    o->check_keys({"climate", "file", "method", "start_month", "realisations", "seed"});
    OperationSpec op;
    op.climate = o->resolve(o->string("climate"));
    op.file = o->resolve(o->string("file"));
    op.operation = operations::read_operation(op.file);
    op.methods = operations::parse_operation_methods(o->optional_string("method").value_or("exact"), path, "field operation.method");
    if (o->contains("start_month")) op.start_months = jobs::parse_start_months(start_months_text(*o), path, "field operation.start_month");
    if (auto r = o->optional_integer("realisations")) {
      if (*r < 1 || *r > 100'000'000) throw InputError(path, "field operation.realisations", "must be 1 .. 100000000");
      op.realisations = static_cast<std::size_t>(*r);
    }
    if (auto seed = o->optional_integer("seed")) op.seed = static_cast<std::uint64_t>(*seed);
    s.operation = std::move(op);
  }
  bool all_costs = true;
  for (const auto& v : s.vessels) all_costs = all_costs && v.cost.has_value();
  s.rank_by = all_costs && !s.job_climate.empty() ? RankBy::p90_cost : RankBy::p90_duration;
  if (auto r = t.optional_string("rank_by")) {
    s.rank_by = parse_rank_by(*r, path);
    if (ranks_by_cost(s.rank_by) && !all_costs)
      throw InputError(path, "field rank_by", "ranking by cost needs a [vessel.cost] table for every vessel");
    if (s.job_climate.empty()) throw InputError(path, "field rank_by", "a ranking by the job needs [job]");
  }
  for (const auto& v : s.vessels) {
    if (v.cost && s.job_climate.empty())
      throw InputError(path, "vessel " + v.name + ", field cost", "a job cost needs [job] (the cost follows the job's duration)");
    if (v.heading_policy == operability::HeadingPolicy::geographic && s.job_climate.empty())
      throw InputError(path, "vessel " + v.name + ", field heading_policy",
                       "geographic follows the job climate's wave directions: it needs [job] with a series climate");
  }
  if (s.scatter_climate.empty() && s.job_climate.empty() && !s.operation)
    throw InputError(path, "", "a study needs [scatter] (workability), [job] (durations) and/or [operation]");
  const auto dir = std::filesystem::path(path).parent_path();
  s.default_out = ((dir.empty() ? std::filesystem::path(".") : dir) / "out" / s.name).string();
  return s;
}

}  // namespace workability::study
