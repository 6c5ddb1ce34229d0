// workability berth-limits (--wamit PREFIX | --vessel DIR) --berth FILE --tz LIST --heading-deg LIST
//                          [--max-surge-p2p-m M] [--max-sway-p2p-m M] [--max-line-utilisation U]
//                          [--max-fender-force-kn F] [--max-fender-utilisation U] [--criteria FILE]
//                          [--check-interpolation]
//                          [--spreading cos-2s|cos-n --spreading-exponent E]
//                          [--duration-h 1] [--seed S] [--first-order-only] [--threads N] --out OUT
// Limiting Hs of a ship at its berth per heading and zero-crossing period (docs/mooring.md,
// "Limits at a berth"; docs/formats/berth.md):
//   OUT/limiting_hs.csv   per heading, Tz and criterion, and the set's ("all"): what `jobs
//                         --limits` and operations read for berth downtime
//   OUT/interpolation_check.csv  with --check-interpolation: the limit midway between periods
//   OUT/notes.txt         the ship, the berth, the criteria and the search
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "mooring/berth_limits.hpp"
#include "mooring/io/berth_criteria.hpp"
#include "mooring/io/moored_ship.hpp"
#include "mooring/moored_run.hpp"
#include "workability/io/criteria_reader.hpp"

namespace {

struct BerthLimitsOptions {
  std::string wamit, vessel, berth, tz, headings, criteria_file, out, spreading = "long-crested";
  double spreading_exponent = 2.0;
  double duration_h = 1.0;
  bool check_interpolation = false;
  workability::mooring::BerthCriteria criteria;
  unsigned seed = 1;
  bool first_order_only = false;
  int threads = 0;
};

void run_berth_limits(const BerthLimitsOptions& o, const workability::Progress& progress) {
  using namespace workability;
  constexpr double deg = std::numbers::pi / 180.0;
  const mooring::Berth berth = mooring::read_berth(o.berth);
  mooring::BerthCriteria criteria = o.criteria;
  if (!o.criteria_file.empty()) {
    const mooring::BerthCriteria from_file = mooring::berth_criteria(operability::read_criteria(o.criteria_file));
    criteria.motions = from_file.motions;
    if (from_file.max_line_utilisation > 0.0) {
      if (criteria.max_line_utilisation > 0.0)
        throw InputError("--max-line-utilisation", "", "the criteria file already limits the line utilisation; give one of the two");
      criteria.max_line_utilisation = from_file.max_line_utilisation;
    }
    if (from_file.max_fender_utilisation > 0.0) {
      if (criteria.max_fender_utilisation > 0.0)
        throw InputError("--max-fender-utilisation", "", "the criteria file already limits the fender utilisation; give one of the two");
      criteria.max_fender_utilisation = from_file.max_fender_utilisation;
    }
  }
  mooring::BerthLimitRequest r;
  r.tz_s = csv::parse_number_grid(o.tz, "--tz", 50, "periods in s");
  for (double h : csv::parse_heading_grid(o.headings, "--heading-deg")) r.headings_rad.push_back(h * deg);
  r.check_interpolation = o.check_interpolation;
  r.spreading = {waves::parse_spreading_kind(o.spreading, "--spreading", ""), o.spreading_exponent};
  throw_if_invalid(waves::validate(r.spreading), "--spreading-exponent", "");
  r.duration_s = o.duration_h * 3600.0;
  r.seed = o.seed;
  r.second_order = !o.first_order_only;
  r.threads = o.threads;
  const mooring::MooredShip ship = mooring::moored_ship(o.wamit, o.vessel, mooring::database_headings(r.headings_rad, r.spreading),
                                                        berth, o.berth, progress);
  progress.say(fmt::format("berth-limits: {} periods x {} headings at {} by bisection on Hs ...", r.tz_s.size(),
                           r.headings_rad.size(), berth.name));
  const mooring::BerthLimits limits = mooring::berth_limiting_hs(ship.db, berth, criteria, r);

  OutputFolder out(o.out);
  out.add("limiting_hs.csv", mooring::format_berth_limiting_hs_csv(limits));
  if (r.check_interpolation) out.add("interpolation_check.csv", mooring::format_interpolation_check_csv(limits));
  out.note("ship: " + ship.source);
  out.note(fmt::format("berth: {} ({}), water depth {:g} m, {} lines, {} fenders", berth.name, o.berth, berth.water_depth_m,
                       berth.lines.size(), berth.fenders.size()));
  out.note(fmt::format("criteria: {}{}", fmt::join(limits.criterion_names, ", "),
                       o.criteria_file.empty() ? "" : " (motions from " + o.criteria_file + ")"));
  double worst = 0.0;
  for (const auto& c : limits.checks) worst = std::max(worst, std::abs(c.interpolated_hs_m - c.direct_hs_m));
  if (r.check_interpolation)
    out.note(fmt::format("interpolation check: {} midpoints between periods; the worst |interpolated - direct| limit is {:.2f} m",
                         limits.checks.size(), worst));
  out.note(fmt::format("each criterion judged on a record of {:g} h after a 300 s start-up, Pierson-Moskowitz (Tp = 1.4049 Tz), "
                       "headings {} deg (the database's), seed {}; bisection on Hs to {:g} m with the same phases; 'capped' = "
                       "still held at {:g} m; the resume limit is the stop limit (a berth has no separate one)",
                       o.duration_h, fmt::join(limits.headings_deg, ", "), o.seed, r.tolerance_m, r.hs_max_m));
  out.note(r.second_order ? "second order: as the ship's database allows (see ship), and the bound long waves unless the berth file leaves them out"
                          : "second order: left out (--first-order-only)");
  if (r.spreading.kind != waves::SpreadingKind::long_crested)
    out.note(fmt::format("short-crested: {} with exponent {:g} about each heading (docs/mooring.md, \"Short-crested seas\")",
                         waves::to_string(r.spreading.kind), r.spreading.exponent));
  out.commit();
  std::string summary;
  for (const auto& c : limits.cells)
    summary += fmt::format(" {:g} deg Tz {:g} s: {:.2f} m ({});", c.heading_deg, c.tz_s, c.all_hs_m, c.governing);
  progress.say("berth-limits:" + summary + " written to " + o.out);
}

const bool registered = workability::cli::register_command(
    "berth-limits", "Limiting Hs of a ship at its berth per period, from time-domain runs (a limiting_hs.csv for jobs)",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<BerthLimitsOptions>();
      sub.add_option("--wamit", o->wamit, "WAMIT case prefix (its .1 .3 .hst .frc, optional .9 for the drift)");
      sub.add_option("--vessel", o->vessel, "Vessel folder (strip theory: first order only; the panel method: with its drift)");
      sub.add_option("--berth", o->berth, "Berth file (docs/formats/berth.md)")->required();
      sub.add_option("--tz", o->tz, "Zero-crossing periods in s: T,T,... or FROM:STEP:TO (at most 50)")->required();
      sub.add_option("--heading-deg", o->headings,
                     "Wave propagation directions in deg, 0 to 360 (180 = head seas): B,B,... or FROM:STEP:TO (at most 36)")
          ->required();
      sub.add_option("--max-surge-p2p-m", o->criteria.max_surge_peak_to_peak_m, "Peak-to-peak surge limit in m")
          ->check(CLI::Range(0.0, 100.0));
      sub.add_option("--max-sway-p2p-m", o->criteria.max_sway_peak_to_peak_m, "Peak-to-peak sway limit in m")
          ->check(CLI::Range(0.0, 100.0));
      sub.add_option("--max-line-utilisation", o->criteria.max_line_utilisation, "Worst line's max tension / breaking load")
          ->check(CLI::Range(0.0, 10.0));
      sub.add_option("--max-fender-force-kn", o->criteria.max_fender_force_kn, "Worst fender's force in kN")
          ->check(CLI::Range(0.0, 1e6));
      sub.add_option("--max-fender-utilisation", o->criteria.max_fender_utilisation,
                     "Worst fender's max force / rated reaction (the last force of its curve)")
          ->check(CLI::Range(0.0, 10.0));
      sub.add_option("--criteria", o->criteria_file,
                     "Motion criteria of a berthed ship (docs/formats/criteria.md; e.g. criteria/sea21-container.toml)");
      sub.add_option("--spreading", o->spreading, "long-crested (default), cos-2s or cos-n: short-crested seas about each heading");
      sub.add_option("--spreading-exponent", o->spreading_exponent, "s of cos-2s or n of cos-n (default 2)")
          ->check(CLI::Range(0.1, 100.0));
      sub.add_flag("--check-interpolation", o->check_interpolation,
                   "Also find the limit midway between periods against the linear interpolation (interpolation_check.csv)");
      sub.add_option("--duration-h", o->duration_h, "Record judged per run in h (default 1, at most 6)")->check(CLI::Range(0.05, 6.0));
      sub.add_option("--seed", o->seed, "Random phases' seed (default 1)");
      sub.add_flag("--first-order-only", o->first_order_only, "Leave out the mean and slowly varying drift");
      workability::cli::add_threads_option(sub, o->threads, "Threads over the periods (0: all cores)");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run_berth_limits(*o, globals.progress()); };
    });

}  // namespace
