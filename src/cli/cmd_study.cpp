// workability study FILE.toml [--out OUT] [--precision engineering|full]
// The whole chain of a study (docs/formats/study.md).
#include <chrono>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "report/study_report.hpp"
#include "study/run_study.hpp"

namespace {

struct StudyOptions {
  std::string file;
  std::string out;
  std::string precision = "engineering";
};

void run(const StudyOptions& o, const workability::Progress& progress) {
  using namespace workability;
  const auto t0 = std::chrono::steady_clock::now();
  const csv::Precision precision = csv::parse_precision(o.precision, "--precision");
  const study::StudySpec spec = study::read_study(o.file);
  const study::StudyResult result = study::run_study(spec, progress);
  OutputFolder out(o.out.empty() ? spec.default_out : o.out);
  report::write_study(result, out, precision);
  out.commit();
  progress.say(fmt::format("study: {} finished in {:.1f} s; report written to {}/report.html (tables: study_ranking.csv, study_summary.csv)", spec.name,
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), out.folder()));
}

const bool registered = workability::cli::register_command(
    "study", "Run a study (vessels, criteria, climates, job) through the whole chain",
    [](CLI::App& sub, const workability::cli::GlobalOptions& globals) -> std::function<void()> {
      auto o = std::make_shared<StudyOptions>();
      sub.add_option("file", o->file, "Study file (reports/<name>.toml)")->required();
      sub.add_option("--out", o->out, "Output folder (default: reports/out/<name> beside the study file)");
      sub.add_option("--precision", o->precision,
                     "engineering (default: numbers rounded per column, docs/formats/study.md) or full (every digit)");
      return [o, &globals] { run(*o, globals.progress()); };
    });

}  // namespace
