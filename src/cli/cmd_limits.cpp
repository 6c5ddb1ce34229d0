// workability limits (--raos FILE | --vessel DIR) --criteria FILE --scatter FILE [...] --out OUT
// Limiting Hs and workability on a scatter diagram, without a climate chain or a job
//: OUT/limiting_hs.csv and OUT/workability.csv.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "climate/io/climate_reader.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "report/study_report.hpp"
#include "study/vessel_responses.hpp"
#include "workability/io/criteria_reader.hpp"
#include "workability/scatter_workability.hpp"

namespace {

struct LimitsOptions {
  std::string raos, vessel, points_from, criteria, scatter, hs_labels = "class-centre", spectrum = "pierson-moskowitz", out;
  double gamma = 3.3;
  std::vector<double> headings_deg{180, 150, 120, 90};
};

void run(const LimitsOptions& o, const workability::Progress& progress) {
  using namespace workability;
  if (o.raos.empty() == o.vessel.empty()) throw InputError("--raos/--vessel", "", "give exactly one of --raos FILE or --vessel DIR");
  study::VesselSpec vs;
  vs.name = "vessel";
  vs.source = o.raos.empty() ? study::VesselSource::vessel_folder : study::VesselSource::raos_csv;
  vs.path = o.raos.empty() ? o.vessel : o.raos;
  vs.points_from = o.points_from;
  std::vector<double> headings;
  for (double h : o.headings_deg) headings.push_back(h * std::numbers::pi / 180.0);
  auto set = operability::read_criteria(o.criteria);
  std::vector<std::string> notes;
  const auto scatter = climate::read_scatter(o.scatter, o.hs_labels, notes);
  operability::LimitOptions lo;
  lo.shape = waves::parse_spectrum_shape(o.spectrum, "--spectrum", "");
  lo.gamma = o.gamma;
  if (lo.shape != waves::SpectrumShape::jonswap && o.gamma != 3.3)
    throw InputError("--gamma", "", "applies to --spectrum jonswap only");
  throw_if_invalid(operability::validate(lo), "--spectrum/--gamma", "");
  progress.say("limits: vessel responses ...");
  const auto responses = study::vessel_responses(vs, headings, false);
  operability::resolve_points(set, responses.points);
  progress.say("limits: limiting Hs ...");
  const auto table = operability::limiting_hs(responses.raos, set, headings, scatter.tz_centre_s, lo, responses.models,
                                              responses.sea_state_raos);
  std::vector<std::vector<double>> workability;
  for (std::size_t ic = 0; ic <= set.criteria.size(); ++ic) workability.push_back(operability::scatter_workability(table, scatter, ic));
  OutputFolder out(o.out);
  for (const auto& n : notes) out.note(n);
  for (const auto& n : responses.notes) out.note(n);
  for (const auto& [kind, entry] : table.diagnostics.by_kind)
    out.note(fmt::format("{} sea states evaluated gave this kind of message; the first: {}", entry.first, entry.second));
  out.add("limiting_hs.csv", report::limiting_hs_csv(table));
  out.add("workability.csv", report::workability_csv(table, workability));
  out.commit();
  progress.say(fmt::format("limits: written to {}/limiting_hs.csv and workability.csv", o.out));
}

const bool registered = workability::cli::register_command(
    "limits", "Limiting Hs and workability of one vessel on a scatter diagram",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<LimitsOptions>();
      sub.add_option("--raos", o->raos, "RAO file (docs/formats/raos.md)");
      sub.add_option("--vessel", o->vessel, "Vessel folder (its hydrodynamics: strip theory or the panel method)");
      sub.add_option("--points-from", o->points_from, "Vessel folder whose named points the criteria use (with --raos)");
      sub.add_option("--criteria", o->criteria, "Criteria file (criteria/*.toml)")->required();
      sub.add_option("--scatter", o->scatter, "Scatter diagram CSV (docs/formats/climate.md)")->required();
      sub.add_option("--hs-labels", o->hs_labels, "class-centre or class-upper");
      sub.add_option("--spectrum", o->spectrum, "jonswap or pierson-moskowitz");
      sub.add_option("--gamma", o->gamma, "JONSWAP peak enhancement");
      sub.add_option("--headings", o->headings_deg, "Wave headings relative to the bow [deg] (180 head seas)")->delimiter(',');
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run(*o, globals.progress()); };
    });

}  // namespace
