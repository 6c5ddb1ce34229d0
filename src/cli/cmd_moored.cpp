// workability moored (--wamit PREFIX | --vessel DIR) --berth FILE --hs H --tp T --heading-deg B
//                    [--duration-h 3] [--seed S] [--first-order-only]
//                    [--spreading cos-2s|cos-n --spreading-exponent E] [--qtf FILE] --out OUT
// One sea state at a berth in the time domain (docs/mooring.md, docs/formats/berth.md):
//   OUT/moored_time_series.csv   motions [m, deg], line tensions and fender forces [kN] every 0.5 s
//   OUT/moored_statistics.csv    per quantity: mean, std, significant, characteristic, min, max,
//                                peak to peak; lines: breaking load and utilisation
//   OUT/notes.txt                the model, the sea state, the berth
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "mooring/io/moored_ship.hpp"
#include "mooring/io/qtf_reader.hpp"
#include "mooring/moored_run.hpp"

namespace {

struct MooredOptions {
  std::string wamit, vessel, berth, out, qtf, spreading = "long-crested";
  double spreading_exponent = 2.0;
  double hs_m = 0.0, tp_s = 0.0, heading_deg = 0.0, duration_h = 3.0;
  unsigned seed = 1;
  bool first_order_only = false;
};

void run_moored_command(const MooredOptions& o, const workability::Progress& progress) {
  using namespace workability;
  constexpr double deg = std::numbers::pi / 180.0;
  const mooring::Berth berth = mooring::read_berth(o.berth);
  const waves::Spreading spreading{waves::parse_spreading_kind(o.spreading, "--spreading", ""), o.spreading_exponent};
  throw_if_invalid(waves::validate(spreading), "--spreading-exponent", "");
  const mooring::MooredShip ship = mooring::moored_ship(o.wamit, o.vessel, mooring::database_headings({o.heading_deg * deg}, spreading),
                                                        berth, o.berth, progress);
  const hydro::HydroDB& db = ship.db;
  const std::string& source = ship.source;
  mooring::MooredSeaState sea;
  sea.hs_m = o.hs_m;
  sea.tp_s = o.tp_s;
  sea.heading_rad = o.heading_deg * deg;
  sea.duration_s = o.duration_h * 3600.0;
  sea.seed = o.seed;
  sea.second_order = !o.first_order_only;
  sea.spreading = spreading;
  progress.say(fmt::format("moored: {} h at {} with {} lines and {} fenders ...", o.duration_h, berth.name,
                           berth.lines.size(), berth.fenders.size()));
  const std::optional<mooring::Qtf> qtf = o.qtf.empty() ? std::nullopt : std::optional<mooring::Qtf>(mooring::read_qtf(o.qtf));
  const mooring::MooredRun run = mooring::run_moored(db, berth, sea, 0.5, qtf ? &*qtf : nullptr);

  OutputFolder out(o.out);
  out.add("moored_time_series.csv", mooring::format_moored_time_series_csv(run));
  out.add("moored_statistics.csv", mooring::format_moored_statistics_csv(run));
  out.note("ship: " + source);
  out.note(fmt::format("berth: {} ({}), water depth {:g} m, {} lines, {} fenders", berth.name, o.berth, berth.water_depth_m,
                       berth.lines.size(), berth.fenders.size()));
  for (const auto& n : run.notes) out.note(n);
  out.note("statistics: significant = 2 std (single amplitude), characteristic = 2 sqrt(2) std (Sea21, berthed ships), "
           "peak_to_peak = max - min over the record; utilisation = max tension / breaking load");
  out.commit();
  double worst = 0.0;
  std::string worst_line;
  for (const auto& s : run.statistics)
    if (s.breaking_load > 0.0 && s.max / s.breaking_load > worst) {
      worst = s.max / s.breaking_load;
      worst_line = s.name;
    }
  progress.say(fmt::format("moored: surge peak to peak {:.2f} m{}; written to {}", run.statistics[0].max - run.statistics[0].min,
                           worst_line.empty() ? "" : fmt::format(", worst line {} at {:.0f} % of its breaking load", worst_line, 100.0 * worst),
                           o.out));
}

const bool registered = workability::cli::register_command(
    "moored", "One sea state at a berth in the time domain: motions, line tensions and fender forces (Cummins equation)",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<MooredOptions>();
      sub.add_option("--wamit", o->wamit, "WAMIT case prefix (its .1 .3 .hst .frc, optional .9 for the drift)");
      sub.add_option("--vessel", o->vessel, "Vessel folder (strip theory: first order only; the panel method: with its far-field drift)");
      sub.add_option("--berth", o->berth, "Berth file (docs/formats/berth.md)")->required();
      sub.add_option("--hs", o->hs_m, "Significant wave height in m")->required()->check(CLI::Range(0.01, 30.0));
      sub.add_option("--tp", o->tp_s, "Peak period in s")->required()->check(CLI::Range(2.0, 30.0));
      sub.add_option("--heading-deg", o->heading_deg, "Wave propagation direction in deg (180 = head seas)")
          ->required()
          ->check(CLI::Range(-360.0, 360.0));
      sub.add_option("--duration-h", o->duration_h, "Simulated hours after the start-up (default 3, at most 24)")
          ->check(CLI::Range(0.01, 24.0));
      sub.add_option("--seed", o->seed, "Random phases' seed (default 1)");
      sub.add_flag("--first-order-only", o->first_order_only, "Leave out the mean and slowly varying drift");
      sub.add_option("--qtf", o->qtf, "Difference-frequency QTF file (docs/formats/qtf.md) in place of Newman's approximation");
      sub.add_option("--spreading", o->spreading, "long-crested (default), cos-2s or cos-n: a short-crested sea about --heading-deg");
      sub.add_option("--spreading-exponent", o->spreading_exponent, "s of cos-2s or n of cos-n (default 2)")
          ->check(CLI::Range(0.1, 100.0));
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run_moored_command(*o, globals.progress()); };
    });

}  // namespace
