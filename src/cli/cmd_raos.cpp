// workability raos (--wamit PREFIX | --capytaine FILE.nc) [--headings DEG,...] --out OUT
// Motion RAOs from a hydrodynamic database:
//   OUT/raos.csv   period_s, omega_rad_s, heading_deg, dof, amplitude, phase_deg
//                  (docs/formats/raos.md), on the database's own frequencies and directions,
//                  or on --headings (interpolated linearly, never extrapolated).
// With --wamit the mass, external damping and stiffness come from PREFIX.frc; with
// --capytaine from the dataset's inertia_matrix and hydrostatic_stiffness.
// A third source, --vessel DIR: strip theory or the panel method from the hull sections (roll
// devices linearised as in a study); with the panel method, --water-depth M puts a flat sea
// floor M metres down.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "hydro/io/database_file.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "hydro/interpolation.hpp"
#include "hydro/io/capytaine.hpp"
#include "hydro/io/wamit.hpp"
#include "response/equations_of_motion.hpp"
#include "response/io/rao_csv.hpp"
#include "hydro/vessel.hpp"
#include "study/vessel_responses.hpp"

namespace {

struct RaosOptions {
  std::string wamit;      ///< prefix without extension
  std::string capytaine;  ///< .nc file
  std::string vessel;     ///< vessel folder (strip theory or the panel method)
  std::string hydrodynamics;  ///< with --vessel: overrides the folder's [hydrodynamics] method
  double water_depth_m = 0.0;  ///< with --vessel and the panel method: the sea floor's depth; 0: deep water
  bool write_wamit = false;  ///< also write the database in WAMIT format (OUT/<name>.1 .3 .hst .frc .pot)
  std::string headings;   ///< "0,45,90" in degrees; empty: the database's own
  std::string out;
};

std::vector<double> parse_headings_deg(const std::string& text) {
  std::vector<double> headings;
  for (double d : workability::csv::parse_heading_grid(text, "--headings"))
    headings.push_back(d * std::numbers::pi / 180.0);
  return headings;
}

workability::hydro::HydroDB load_database(const RaosOptions& o) {
  using namespace workability::hydro;
  return o.wamit.empty() ? load_database(DatabaseFile::capytaine, o.capytaine) : load_database(DatabaseFile::wamit, o.wamit);
}

void run_raos(const RaosOptions& o, const workability::Progress& progress) {
  using namespace workability;
  std::vector<double> headings = o.headings.empty() ? std::vector<double>{} : parse_headings_deg(o.headings);
  OutputFolder out(o.out);
  response::RaoSet raos;
  hydro::HydroDB db;
  if (!o.vessel.empty()) {
    // The folder's hydrodynamics (strip theory or the panel method) on the study's frequencies;
    // its default headings (0..180 deg by 15) unless given. Roll damping devices of the folder enter
    // linearised at their reference amplitude, as in a study.
    if (headings.empty()) headings = study::default_headings();
    study::VesselSpec spec;
    spec.name = o.vessel;
    spec.path = o.vessel;
    if (!o.hydrodynamics.empty()) {
      spec.hydrodynamics = hydro::parse_hydrodynamic_method(o.hydrodynamics, "--hydrodynamics", "");
    }
    if (o.water_depth_m != 0.0) {
      if (!(o.water_depth_m > 0.0) || !std::isfinite(o.water_depth_m))
        throw InputError("--water-depth", "", fmt::format("{} m: must be a positive depth", o.water_depth_m));
      spec.water_depth_m = o.water_depth_m;
      spec.water_depth_source = "--water-depth";
    }
    progress.say("raos: hydrodynamics from the hull sections ...");
    const auto responses = study::vessel_responses(spec, headings, false);
    for (const auto& n : responses.notes) out.note(n);
    raos = responses.raos;
    if (o.write_wamit) db = *responses.database;
  } else {
    db = load_database(o);
    out.note("database: " + db.provenance.source + " (" + hydro::to_string(db.provenance.origin) + "): " + db.provenance.notes);
    if (!headings.empty()) {
      db = hydro::interpolate(db, {}, headings);
      out.note("excitation interpolated linearly in heading onto --headings " + o.headings + " deg");
    }
    raos = response::solve_raos(db);
  }
  out.add("raos.csv", response::format_rao_csv(raos));
  if (o.write_wamit) {
    const std::string name = std::filesystem::path(o.vessel.empty() ? (o.wamit.empty() ? o.capytaine : o.wamit) : o.vessel).filename().string();
    for (const auto& [extension, text] : hydro::format_wamit(db)) out.add(name + "." + extension, text);
    out.note("the hydrodynamic database is also written in WAMIT format (ULEN = 1) as " + name + ".*");
  }
  out.commit();
  progress.say(fmt::format("raos: {} frequencies x {} headings written to {}/raos.csv", raos.frequency_count(),
                           raos.heading_count(), o.out));
}

const bool registered = workability::cli::register_command(
    "raos", "Motion RAOs from a hydrodynamic database (WAMIT or Capytaine) by the 6-DOF equations of motion",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<RaosOptions>();
      auto* wamit = sub.add_option("--wamit", o->wamit, "WAMIT case: path without extension (reads .1 .3 .hst .frc, and .pot .cfg .gdf .out if present)");
      auto* capytaine = sub.add_option("--capytaine", o->capytaine, "Capytaine NetCDF dataset (.nc)");
      auto* vessel = sub.add_option("--vessel", o->vessel, "Vessel folder: hydrodynamics from its hull sections, by its [hydrodynamics] method (docs/formats/vessel.md)");
      sub.add_option("--hydrodynamics", o->hydrodynamics, "With --vessel: strip-theory or panel-method, instead of the folder's method")->needs(vessel);
      sub.add_option("--water-depth", o->water_depth_m, "With --vessel and the panel method: the flat sea floor's depth in m (default: deep water)")->needs(vessel);
      wamit->excludes(capytaine);
      wamit->excludes(vessel);
      capytaine->excludes(wamit);
      capytaine->excludes(vessel);
      vessel->excludes(wamit);
      vessel->excludes(capytaine);
      sub.add_flag("--write-wamit", o->write_wamit, "Also write the hydrodynamic database in WAMIT format (.1 .3 .hst .frc .pot)");
      sub.add_option("--headings", o->headings, "Wave directions in degrees: H,H,... or FROM:STEP:TO (docs/formats.md, \"Heading lists\"; default: the database's own)");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] {
        if (o->wamit.empty() && o->capytaine.empty() && o->vessel.empty())
          throw workability::InputError("raos", "", "give one source: --wamit PREFIX, --capytaine FILE.nc or --vessel DIR");
        run_raos(*o, globals.progress());
      };
    });

}  // namespace
