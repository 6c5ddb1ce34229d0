#include "study/study_spec.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "core/toml_file.hpp"

namespace workability::study {

StudySpec read_study(const std::string& path) {
  const auto t = TomlTable::read_file(path);
  t.check_keys({"name", "description", "criteria", "headings_deg", "heading_weights", "spectrum", "vessel", "scatter", "job"});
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
  for (const auto& v : t.tables("vessel")) {
    v.check_keys({"name", "folder", "raos", "wamit", "capytaine", "points_from", "hydrodynamics"});
    VesselSpec vs;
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
    s.vessels.push_back(vs);
  }
  if (s.vessels.empty()) throw InputError(path, "vessel", "no [[vessel]] entries");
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
    if (j->contains("start_month")) {
      // One month (1..12 or "mar"), a list of them, or "all".
      std::string months;
      try {
        months = j->string("start_month");
      } catch (const InputError&) {
        try {
          for (double m : j->numbers("start_month")) months += (months.empty() ? "" : ",") + fmt::format("{:g}", m);
        } catch (const InputError&) {
          months = std::to_string(j->integer("start_month"));
        }
      }
      s.job.start_months = jobs::parse_start_months(months, path, "field job.start_month");
    }
    if (auto r = j->optional_integer("realisations")) {
      if (*r < 1 || *r > 100'000'000) throw InputError(path, "field job.realisations", "must be 1 .. 100000000");
      s.job.realisations = static_cast<std::size_t>(*r);
    }
    if (auto seed = j->optional_integer("seed")) s.job.seed = static_cast<std::uint64_t>(*seed);
  }
  if (s.scatter_climate.empty() && s.job_climate.empty())
    throw InputError(path, "", "a study needs [scatter] (workability) and/or [job] (durations)");
  const auto dir = std::filesystem::path(path).parent_path();
  s.default_out = ((dir.empty() ? std::filesystem::path(".") : dir) / "out" / s.name).string();
  return s;
}

}  // namespace workability::study
