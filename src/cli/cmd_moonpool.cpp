// workability moonpool --vessel DIR --heading-deg H[,H...]|FROM:STEP:TO --amplitude-m A[,A...]
//                      [--periods P,P,... | --periods FROM:STEP:TO] [--threads N] --out OUT
// Amplitude-dependent moonpool relative-motion response functions:
//   OUT/moonpool_response.csv  period_s, omega_rad_s, heading_deg, amplitude_m,
//                              relative_motion_rao_m_per_m, phase_deg, ... (docs/formats/moonpool.md)
//   OUT/notes.txt              piston-mode period, where the ship motions came from, fallbacks
// Ship motions: the vessel's hydrodynamics (strip theory or the panel method, hydro/vessel_database.hpp) and the 6-DOF
// equations of motion (response/equations_of_motion.hpp) at exactly the requested frequencies.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "core/toml_file.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/vessel_database.hpp"
#include "response/equations_of_motion.hpp"
#include "response/moonpool/moonpool_io.hpp"
#include "response/moonpool/moonpool_response.hpp"

namespace {

struct MoonpoolOptions {
  std::string vessel;
  std::string heading_deg;
  std::vector<double> amplitude_m;
  std::string periods = "3:0.333333333333:16";  // 40 periods, 3 .. 16 s
  int threads = 0;
  std::string out;
};

void run_moonpool(const MoonpoolOptions& o, const workability::Progress& progress) {
  using namespace workability;
  namespace mp = response::moonpool;
  if (o.amplitude_m.empty()) throw InputError("--amplitude-m", "", "expected at least one wave amplitude in m");
  for (double a : o.amplitude_m)
    if (!(a > 0.0) || !std::isfinite(a))
      throw InputError("--amplitude-m", "", fmt::format("wave amplitudes must be > 0 m, got {}", a));

  const hydro::VesselModel vessel = hydro::read_vessel(o.vessel);
  const std::string manifest_path = vessel.folder + "/vessel.toml";
  const auto moonpool = mp::read_moonpool(vessel);
  if (!moonpool)
    throw InputError(manifest_path, "field moonpool", "missing table [moonpool] (docs/formats/moonpool.md)");

  // Frequencies ascending (periods descending), headings ascending, for the hydrodynamics.
  const std::vector<double> periods =
      workability::csv::parse_number_grid(o.periods, "--periods", mp::max_moonpool_periods, "periods in seconds");
  std::vector<double> omega;
  for (auto it = periods.rbegin(); it != periods.rend(); ++it) omega.push_back(2.0 * std::numbers::pi / *it);
  std::vector<double> headings;
  for (double h : workability::csv::parse_heading_grid(o.heading_deg, "--heading-deg"))
    headings.push_back(h * std::numbers::pi / 180.0);

  progress.say(fmt::format("moonpool: {} for {} at {} periods x {} headings ...", hydro::to_string(vessel.hydrodynamics.method),
                           vessel.name, omega.size(), headings.size()));
  hydro::DatabaseRequest request;
  request.omega_rad_s = omega;
  request.heading_rad = headings;
  request.threads = o.threads;
  const hydro::HydroDB db = hydro::vessel_database(vessel, request);
  const response::RaoSet raos = response::solve_raos(db);

  mp::MoonpoolResponseOptions options;
  std::vector<double> amplitudes = o.amplitude_m;
  std::sort(amplitudes.begin(), amplitudes.end());
  options.amplitudes_m = amplitudes;
  options.rho_kg_m3 = db.rho_kg_m3;
  options.g_m_s2 = db.g_m_s2;
  options.threads = o.threads;
  progress.say(fmt::format("moonpool: {} time-domain simulations ...", omega.size() * headings.size() * amplitudes.size()));
  const auto response = mp::compute_moonpool_response(*moonpool, vessel.lpp_m, raos, options);

  OutputFolder out(o.out);
  out.add("moonpool_response.csv", mp::format_moonpool_response_csv(response));
  out.note(fmt::format("moonpool: {} {} m at station {} (x = {} m, y = {} m), keel opening {} m below the waterline",
                       mp::to_string(moonpool->shape),
                       moonpool->shape == mp::MoonpoolShape::circular ? moonpool->diameter_m : moonpool->length_m,
                       moonpool->station, response.position_m.x(), response.position_m.y(), moonpool->keel_draught_m));
  out.note(fmt::format("piston-mode natural period T0 = {:.3f} s (2 pi sqrt((T + a_h / (rho A)) / g))",
                       response.piston_natural_period_s));
  out.note("ship motions: " + db.provenance.source + " (" + hydro::to_string(db.provenance.origin) +
           ") and the 6-DOF equations of motion without viscous roll damping" +
           (moonpool->offset_m == 0.0 ? " (the moonpool is on the centre line: roll does not enter its vertical motion)"
                                      : " (the moonpool is off the centre line: undamped roll enters its vertical motion)"));
  out.note("relative motion h: water surface in the moonpool relative to the ship, first harmonic per unit wave "
           "amplitude; phase relative to the wave crest at midship, e^{+i w t}");
  std::size_t fallbacks = 0;
  for (const auto& c : response.cells) fallbacks += c.describing_function_fallback ? 1u : 0u;
  if (fallbacks > 0)
    out.note(fmt::format("{} of {} cells: the time domain was not periodic or the column emptied (|h| reached the keel "
                         "opening); their rows give the describing-function value (method = describing_function)",
                         fallbacks, response.cells.size()));
  out.commit();
  progress.say(fmt::format("moonpool: T0 = {:.2f} s; {} rows written to {}/moonpool_response.csv",
                           response.piston_natural_period_s, response.cells.size(), o.out));
}

const bool registered = workability::cli::register_command(
    "moonpool", "Moonpool relative-motion response functions (nonlinear water column, time domain)",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<MoonpoolOptions>();
      sub.add_option("--vessel", o->vessel, "Vessel folder with vessel.toml and a [moonpool] table")->required();
      sub.add_option("--heading-deg,--headings", o->heading_deg,
                     "Wave direction(s) in degrees (180 head seas, 90 beam seas): H,H,... or FROM:STEP:TO "
                     "(docs/formats.md, \"Heading lists\")")
          ->required();
      sub.add_option("--amplitude-m", o->amplitude_m, "Regular-wave amplitude(s) in m (MARIN: 1,3)")
          ->required()
          ->delimiter(',');
      sub.add_option("--periods", o->periods, "Wave periods in s: P,P,... or FROM:STEP:TO (default 3:0.3333:16, 40 periods)");
      workability::cli::add_threads_option(sub, o->threads, "Worker threads");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run_moonpool(*o, globals.progress()); };
    });

}  // namespace
