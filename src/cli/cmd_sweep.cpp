// workability sweep SWEEP.toml [--threads N] [--precision full] --out OUT
// One study's vessels and job or operation over many sites (docs/sweep.md): OUT/sweep_results.csv,
// OUT/sweep_sites.csv, OUT/sweep_operation_results.csv, OUT/sweep_errors.csv. A failed site does not stop the sweep; the exit
// status is then 4 (docs/sweep.md, "Exit status").
#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "report/sweep_report.hpp"
#include "study/sweep.hpp"

namespace {

struct SweepOptions {
  std::string file, out, precision = "engineering";
  int threads = 0;
};

/// Thrown after the outputs are written when sites failed: main turns it into exit status 4.
void run_sweep_command(const SweepOptions& o, const workability::Progress& progress) {
  using namespace workability;
  const csv::Precision precision = csv::parse_precision(o.precision, "--precision");
  const study::SweepSpec spec = study::read_sweep(o.file);
  const study::SweepResult result = study::run_sweep(spec, o.threads, progress);
  OutputFolder out(o.out);
  report::add_sweep_tables(spec, result, out, precision);
  out.commit();
  progress.say(fmt::format("sweep: {} sites x {} vessels in {:.1f} s: {} rows, {} failed sites; written to {}", spec.sites.size(),
                           spec.study.vessels.size(), result.wall_s, result.rows.size(), result.failures.size(), o.out));
  if (!result.failures.empty()) throw cli::PartialFailure(fmt::format("{} of {} sites failed (see {}/sweep_errors.csv)",
                                                                      result.failures.size(), spec.sites.size(), o.out));
}

const bool registered = workability::cli::register_command(
    "sweep", "One study's vessels and job or operation over many sites: long-format durations, a per-site summary, failed sites listed",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<SweepOptions>();
      sub.add_option("file", o->file, "Sweep file (docs/sweep.md)")->required();
      workability::cli::add_threads_option(sub, o->threads, "Threads over the sites");
      sub.add_option("--precision", o->precision, "engineering (default: rounded for reading) or full");
      sub.add_option("--out", o->out, "Output folder")->required();
      return [o, &globals] { run_sweep_command(*o, globals.progress()); };
    });

}  // namespace
