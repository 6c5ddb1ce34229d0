#include "study/limits_run.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "climate/io/climate_reader.hpp"
#include "core/degrees.hpp"
#include "core/error.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/scatter_workability.hpp"

namespace workability::study {

namespace {

std::string degrees_list(const std::vector<double>& rad) {
  std::string text;
  for (double h : rad) text += (text.empty() ? "" : ", ") + fmt::format("{:g}", to_degrees(h));
  return text;
}

// The scatter diagram from a climate folder (its climate.toml states the Hs labels) or from a
// CSV (its header, else --hs-labels; never assumed: docs/formats/limits.md).
climate::ScatterDiagram read_scatter_source(const LimitsSpec& spec, std::string& name, std::vector<std::string>& notes) {
  if (std::filesystem::is_directory(spec.scatter)) {
    if (spec.hs_labels)
      throw InputError("--hs-labels", "", fmt::format("{} is a climate folder: its climate.toml states the Hs labels; drop "
                                                      "--hs-labels", spec.scatter));
    climate::Climate c = climate::read_climate(spec.scatter);
    if (!c.scatter) throw InputError("--scatter", "", fmt::format("climate {} has no scatter diagram ([scatter])", spec.scatter));
    for (auto& n : c.notes) notes.push_back(std::move(n));
    name = c.name;
    return std::move(*c.scatter);
  }
  name = spec.scatter;
  return climate::read_scatter_stated(spec.scatter, spec.hs_labels, "--hs-labels", notes);
}

}  // namespace

void note_energy_outside(const operability::LimitTable& t, const std::string& who, std::vector<std::string>& notes) {
  // One line per table: the periods where more than 1 % of the energy is missed.
  std::string list;
  for (std::size_t ip = 0; ip < t.period_s.size(); ++ip)
    if (t.energy_outside_raos[ip] > 0.01)
      list += fmt::format("{}{:.1f} % at period {:g} s", list.empty() ? "" : ", ", 100.0 * t.energy_outside_raos[ip], t.period_s[ip]);
  if (!list.empty())
    notes.push_back(fmt::format("{}: part of the wave energy lies outside the RAO frequencies and is not counted in the "
                                "responses: {}", who, list));
}

std::vector<std::string> limit_method_notes(const operability::CriteriaSet& set, const std::vector<double>& heading_rad,
                                            const operability::LimitOptions& o) {
  std::vector<std::string> notes;
  notes.push_back(fmt::format("headings {} deg relative to the bow (180 head seas); RAOs interpolated linearly between "
                              "their headings, never extrapolated", degrees_list(heading_rad)));
  std::string spectrum = waves::to_string(o.shape);
  if (o.shape == waves::SpectrumShape::jonswap) spectrum += fmt::format(" (gamma {:g})", o.gamma);
  notes.push_back(fmt::format("spectrum {} on the scatter's {} classes; {}", spectrum, waves::to_string(o.period_kind),
                              o.spreading.kind == waves::SpreadingKind::long_crested
                                  ? std::string("long-crested (no spreading)")
                                  : fmt::format("spreading {} (exponent {:g})", waves::to_string(o.spreading.kind),
                                                o.spreading.exponent)));
  for (const auto& c : set.criteria)
    notes.push_back(fmt::format("criterion {}: statistic {}", c.name, waves::describe(c.statistic)));
  return notes;
}

LimitsResult run_limits(const LimitsSpec& spec, const Progress& progress) {
  LimitsResult r;
  // Options first, so that a contradiction is refused before any file is read.
  r.options.shape = waves::parse_spectrum_shape(spec.spectrum, "--spectrum", "");
  // Given with another spectrum, --gamma would be silently ignored: refused whatever its value.
  if (spec.gamma && r.options.shape != waves::SpectrumShape::jonswap)
    throw InputError("--gamma", "", "applies to --spectrum jonswap only");
  if (spec.gamma) r.options.gamma = *spec.gamma;
  throw_if_invalid(operability::validate(r.options), "--spectrum/--gamma", "");
  if (spec.heading_rad.empty()) throw InputError("--headings", "", "expected at least one heading");

  r.criteria = operability::read_criteria(spec.criteria_file);
  const climate::ScatterDiagram scatter = read_scatter_source(spec, r.scatter_name, r.notes);
  progress.say("limits: vessel responses ...");
  const VesselResponses responses = vessel_responses(spec.vessel, spec.heading_rad, false);
  for (const auto& n : responses.notes) r.notes.push_back(n);
  operability::resolve_points(r.criteria, responses.points);
  progress.say("limits: limiting Hs ...");
  r.table = operability::limiting_hs(responses.raos, r.criteria, spec.heading_rad, scatter.tz_centre_s, r.options,
                                     responses.models, responses.sea_state_raos);
  for (std::size_t ic = 0; ic <= r.criteria.criteria.size(); ++ic)
    r.workability.push_back(operability::scatter_workability(r.table, scatter, ic));
  for (auto& n : limit_method_notes(r.criteria, spec.heading_rad, r.options)) r.notes.push_back(std::move(n));
  note_energy_outside(r.table, spec.vessel.name, r.notes);
  for (const auto& [kind, entry] : r.table.diagnostics.by_kind)
    r.notes.push_back(fmt::format("{} sea states evaluated gave this kind of message; the first: {}", entry.first, entry.second));
  r.notes.push_back(fmt::format("workability.csv: on the scatter diagram of {}; a scatter cell counts as workable only when "
                                "its whole Hs class lies under the limiting Hs at its period", r.scatter_name));
  return r;
}

}  // namespace workability::study
