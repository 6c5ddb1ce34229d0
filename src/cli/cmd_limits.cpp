// workability limits (--raos FILE | --vessel DIR) --criteria FILE --scatter FOLDER|FILE [...] --out OUT
// Limiting Hs and workability on a scatter diagram, without a climate chain or a job
// (study/limits_run.hpp): OUT/limiting_hs.csv, OUT/workability.csv and notes.txt.
#include <filesystem>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "report/study_report.hpp"
#include "study/limits_run.hpp"

namespace {

struct LimitsOptions {
  std::string raos, vessel, points_from, criteria, scatter, spectrum = "pierson-moskowitz", out;
  std::optional<std::string> hs_labels;
  std::optional<double> gamma;
  std::string headings = "90:30:180";
  std::string precision = "engineering";
};

void run(const LimitsOptions& o, const workability::Progress& progress) {
  using namespace workability;
  if (o.raos.empty() == o.vessel.empty()) throw InputError("--raos/--vessel", "", "give exactly one of --raos FILE or --vessel DIR");
  const csv::Precision precision = csv::parse_precision(o.precision, "--precision");
  study::LimitsSpec spec;
  spec.vessel.source = o.raos.empty() ? study::VesselSource::vessel_folder : study::VesselSource::raos_csv;
  spec.vessel.path = o.raos.empty() ? o.vessel : o.raos;
  spec.vessel.name = std::filesystem::path(spec.vessel.path).lexically_normal().filename().string();
  if (spec.vessel.name.empty()) spec.vessel.name = "vessel";
  spec.vessel.points_from = o.points_from;
  for (double h : csv::parse_heading_grid(o.headings, "--headings")) spec.heading_rad.push_back(h * std::numbers::pi / 180.0);
  spec.criteria_file = o.criteria;
  spec.scatter = o.scatter;
  spec.hs_labels = o.hs_labels;
  spec.spectrum = o.spectrum;
  spec.gamma = o.gamma;
  const study::LimitsResult r = study::run_limits(spec, progress);
  OutputFolder out(o.out);
  for (const auto& n : r.notes) out.note(n);
  out.add("limiting_hs.csv", report::limiting_hs_csv(r.table, precision));
  out.add("workability.csv", report::workability_csv(r.table, r.workability, precision));
  if (precision == csv::Precision::engineering)
    out.note("numbers rounded to engineering precision (Hs 0.01 m, periods 0.01 s, percentages 0.1 %; docs/formats/study.md, "
             "\"Precision\"); --precision full keeps every digit");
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
      sub.add_option("--scatter", o->scatter,
                     "Climate folder with a [scatter] (e.g. climates/northatlantic-iacs-rec34), or a scatter CSV "
                     "(docs/formats/climate.md)")->required();
      sub.add_option("--hs-labels", o->hs_labels,
                     "class-centre or class-upper: only for a scatter CSV whose header does not state it "
                     "(docs/formats/limits.md)");
      sub.add_option("--spectrum", o->spectrum, "jonswap or pierson-moskowitz (default)");
      sub.add_option("--gamma", o->gamma, "JONSWAP peak enhancement (default 3.3; with --spectrum jonswap only)");
      sub.add_option("--headings", o->headings,
                     "Wave headings relative to the bow [deg] (180 head seas): H,H,... or FROM:STEP:TO, default 90:30:180 "
                     "(docs/formats.md, \"Heading lists\")");
      sub.add_option("--out", o->out, "Output folder")->required();
      sub.add_option("--precision", o->precision, "engineering (default: numbers rounded per column) or full (every digit)");
      return [o, &globals] { run(*o, globals.progress()); };
    });

}  // namespace
