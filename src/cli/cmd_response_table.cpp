// workability response-table (--vessel DIR | --raos FILE | --wamit PREFIX) --criteria FILE
//                            [--headings LIST] [--tz LIST | --tp LIST] [--hs LIST]
//                            [--spectrum SHAPE] [--gamma G] [--check-points N] [--threads N] --out OUT
// Every criterion's value on a grid of sea states, built once for forecasts
// (docs/response_table.md): OUT/response_table.csv, OUT/interpolation_check.csv, OUT/manifest.toml.
#include <numbers>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "study/response_table_run.hpp"
#include "waves/spectrum.hpp"

namespace {

struct ResponseTableOptions {
  std::string vessel, raos, wamit, criteria;
  std::string headings = "0:15:180", tz, tp, hs = "0.5:0.5:8";
  std::string spectrum = "pierson-moskowitz";
  double gamma = 3.3;
  std::size_t check_points = 4;
  int threads = 0;
  std::string berth;
  double moored_duration_h = 1.0;
  std::string out;
};

void run_response_table(const ResponseTableOptions& o, const workability::Progress& progress) {
  using namespace workability;
  constexpr double deg = std::numbers::pi / 180.0;
  study::ResponseTableRequest r;
  r.vessel.source = !o.vessel.empty() ? study::VesselSource::vessel_folder
                    : !o.raos.empty() ? study::VesselSource::raos_csv
                                      : study::VesselSource::wamit;
  r.vessel.path = !o.vessel.empty() ? o.vessel : (!o.raos.empty() ? o.raos : o.wamit);
  r.vessel.name = r.vessel.path;
  r.vessel.berth = o.berth;
  r.moored_duration_h = o.moored_duration_h;
  r.criteria_file = o.criteria;
  for (double h : csv::parse_heading_grid(o.headings, "--headings")) r.heading_rad.push_back(h * deg);
  r.options.period_kind = o.tp.empty() ? waves::PeriodKind::tz : waves::PeriodKind::tp;
  r.period_s = csv::parse_number_grid(o.tp.empty() ? (o.tz.empty() ? std::string("3:1:14") : o.tz) : o.tp,
                                      o.tp.empty() ? "--tz" : "--tp", operability::max_table_periods, "periods in s");
  r.hs_m = csv::parse_number_grid(o.hs, "--hs", operability::max_table_heights, "wave heights in m");
  r.options.shape = waves::parse_spectrum_shape(o.spectrum, "--spectrum", "");
  r.options.gamma = o.gamma;
  r.check_points = o.check_points;
  r.threads = o.threads;
  const study::ResponseTableRun run = study::build_response_table(r, progress);
  OutputFolder out(o.out);
  out.add("response_table.csv", operability::format_response_table_csv(run.table));
  out.add("interpolation_check.csv", operability::format_table_checks_csv(run.table));
  out.add("manifest.toml", operability::format_table_manifest(run.table, run.provenance));
  for (const auto& n : run.provenance.notes) out.note(n);
  for (const auto& n : run.table.notes) out.note(n);
  out.commit();
  progress.say(fmt::format("response-table: {} values written to {}/response_table.csv", run.table.value.size(), o.out));
}

const bool registered = workability::cli::register_command(
    "response-table", "Every criterion's value on a grid of sea states (heading x period x Hs), for forecasts",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<ResponseTableOptions>();
      auto* vessel = sub.add_option("--vessel", o->vessel, "Vessel folder (docs/formats/vessel.md): its responses as a study computes them");
      auto* raos = sub.add_option("--raos", o->raos, "RAO CSV file (docs/formats/raos.md)");
      auto* wamit = sub.add_option("--wamit", o->wamit, "WAMIT case: path without extension");
      vessel->excludes(raos)->excludes(wamit);
      raos->excludes(wamit);
      sub.add_option("--criteria", o->criteria, "Criteria file (docs/formats/criteria.md)")->required();
      auto* berth = sub.add_option("--berth", o->berth, "Berth file (docs/formats/berth.md): the ship at its berth, from time-domain runs on the table's grid");
      berth->excludes(raos);
      sub.add_option("--moored-duration-h", o->moored_duration_h, "A berthed ship: hours of each time-domain run (default 1)")
          ->check(CLI::Range(0.1, 24.0));
      sub.add_option("--headings", o->headings, "Wave directions in deg: H,H,... or FROM:STEP:TO (default 0:15:180)");
      auto* tz = sub.add_option("--tz", o->tz, "Zero-crossing periods in s: T,T,... or FROM:STEP:TO (default 3:1:14)");
      auto* tp = sub.add_option("--tp", o->tp, "Peak periods in s instead of --tz");
      tz->excludes(tp);
      sub.add_option("--hs", o->hs, "Significant wave heights in m: H,H,... or FROM:STEP:TO (default 0.5:0.5:8)");
      sub.add_option("--spectrum", o->spectrum, "pierson-moskowitz (default), jonswap, ...");
      sub.add_option("--gamma", o->gamma, "JONSWAP peak enhancement (default 3.3)")->check(CLI::Range(1.0, 10.0));
      sub.add_option("--check-points", o->check_points, "Sea states midway between grid points evaluated directly (default 4)")
          ->check(CLI::Range(0, 100));
      sub.add_option("--threads", o->threads, "Threads (0: all cores)")->check(CLI::Range(0, 256));
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] {
        if (o->vessel.empty() && o->raos.empty() && o->wamit.empty())
          throw workability::InputError("response-table", "", "give one source: --vessel DIR, --raos FILE or --wamit PREFIX");
        run_response_table(*o, globals.progress());
      };
    });

}  // namespace
