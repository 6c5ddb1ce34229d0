// workability roll-damping --vessel DIR --roll-amplitude-deg A (--omega-rad-s W | --period-s T)
//                          [--method ikeda|simplified-ikeda] --out OUT
// Roll damping by components at one amplitude and frequency:
//   OUT/roll_damping.csv  component, b44_N_m_s (equivalent linear at A and W), b44_hat
//                         (B44 / (rho V B^2) sqrt(B / (2 g))), b1_N_m_s, b2_N_m_s2 (the linear
//                         and quadratic parts); the rows end with "total".
// The wave part of the full Ikeda method is the potential damping B44(W) of the vessel's
// hydrodynamics (strip theory or the panel method); the simplified method uses its own regression. Notes (validity warnings,
// derived hull coefficients) go to OUT/notes.txt.
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "hydro/io/vessel_reader.hpp"
#include "hydro/vessel_database.hpp"
#include "response/roll/io/roll_devices_reader.hpp"
#include "response/roll/sea_state_roll.hpp"

namespace {

struct RollDampingOptions {
  std::string vessel;
  double roll_amplitude_deg = 0.0;
  double omega_rad_s = 0.0;
  double period_s = 0.0;
  std::string method;  // empty: the vessel's [roll_damping] method
  std::string out;
};

void run_roll_damping(const RollDampingOptions& o, const workability::Progress& progress) {
  using namespace workability;
  namespace roll = response::roll;
  if (!(o.roll_amplitude_deg > 0.0) || !(o.roll_amplitude_deg < 90.0))
    throw InputError("--roll-amplitude-deg", "", fmt::format("must lie in (0, 90) deg, got {}", o.roll_amplitude_deg));
  if ((o.omega_rad_s > 0.0) == (o.period_s > 0.0))
    throw InputError("--omega-rad-s", "", "give exactly one of --omega-rad-s and --period-s, positive");
  const double w = o.omega_rad_s > 0.0 ? o.omega_rad_s : 2.0 * std::numbers::pi / o.period_s;
  if (o.roll_amplitude_deg < 0.5 && o.roll_amplitude_deg > 0.0)
    progress.say("roll-damping: note: a roll amplitude below 0.5 deg; degrees are expected, not radians");
  const double phi_a = o.roll_amplitude_deg * std::numbers::pi / 180.0;

  const hydro::VesselModel vessel = hydro::read_vessel(o.vessel);
  roll::RollDevices devices = roll::read_roll_devices(vessel);
  roll::DampingMethod method = devices.settings.method;
  if (!o.method.empty()) method = roll::parse_damping_method(o.method, "--method", "");
  if (method == roll::DampingMethod::none)
    throw InputError("--method", "", "expected ikeda or simplified-ikeda (the vessel's method is none)");

  progress.say(fmt::format("roll-damping: potential damping of {} ({}) at w = {:.4f} rad/s ...", vessel.name,
                           hydro::to_string(vessel.hydrodynamics.method), w));
  hydro::DatabaseRequest request;
  request.omega_rad_s = {w};
  request.heading_rad = {std::numbers::pi / 2.0};
  const hydro::HydroDB db = hydro::vessel_database(vessel, request);

  OutputFolder out(o.out);
  std::vector<std::string> notes;
  const roll::IkedaHull hull = roll::ikeda_hull_from_vessel(vessel, db, devices.settings.sharp_cornered, notes);
  roll::FluidOptions fluid;
  fluid.rho_kg_m3 = db.rho_kg_m3;
  fluid.g_m_s2 = db.g_m_s2;
  fluid.kinematic_viscosity_m2_s = devices.settings.kinematic_viscosity_m2_s;
  roll::IkedaHull h = hull;
  if (devices.bilge_keels) h.bilge_keels = *devices.bilge_keels;
  const roll::RollDampingResult r =
      method == roll::DampingMethod::ikeda ? roll::ikeda_roll_damping(h, phi_a, w, db.radiation_damping.front()(3, 3), fluid)
                                           : roll::simplified_ikeda_roll_damping(roll::simplified_input(h), phi_a, w, fluid);
  csv::Writer table({"component", "b44_N_m_s", "b44_hat", "b1_N_m_s", "b2_N_m_s2"});
  auto row = [&](const roll::DampingComponent& c) {
    table.cell(c.name).cell(c.b44_eq).cell(c.b44_hat).cell(c.b1).cell(c.b2);
    table.end_row();
  };
  for (const auto& c : r.components) row(c);
  row(r.total);
  out.add("roll_damping.csv", table.text());
  for (const auto& n : notes) out.note(n);
  for (const auto& n : r.warnings) out.note(n);
  out.note(fmt::format("method {}, roll amplitude {} deg, omega {:.6g} rad/s (period {:.4g} s), vessel {}", r.method,
                       o.roll_amplitude_deg, w, 2.0 * std::numbers::pi / w, o.vessel));
  out.commit();
  progress.say(fmt::format("roll-damping: total B44 = {:.4g} N m s (b44_hat {:.4g}); wrote {}/roll_damping.csv",
                           r.total.b44_eq, r.total.b44_hat, o.out));
}

const bool registered = workability::cli::register_command(
    "roll-damping", "Roll damping by components (Ikeda, simplified Ikeda) at one amplitude and frequency",
    [](CLI::App& sub, const workability::cli::GlobalOptions& g) -> std::function<void()> {
      auto opts = std::make_shared<RollDampingOptions>();
      sub.add_option("--vessel", opts->vessel, "Vessel folder (vessel.toml with [bilge_keels], [roll_damping])")
          ->required();
      sub.add_option("--roll-amplitude-deg", opts->roll_amplitude_deg, "Roll amplitude [deg]")->required();
      auto* omega = sub.add_option("--omega-rad-s", opts->omega_rad_s, "Roll frequency [rad/s]");
      auto* period = sub.add_option("--period-s", opts->period_s, "Roll period [s]");
      omega->excludes(period);
      period->excludes(omega);
      sub.add_option("--method", opts->method, "ikeda or simplified-ikeda (default: the vessel's [roll_damping].method)");
      sub.add_option("--out", opts->out, "Output folder")->required();
      return [opts, &g] { run_roll_damping(*opts, g.progress()); };
    });

}  // namespace
