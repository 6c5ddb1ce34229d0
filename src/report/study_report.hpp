// CSV tables of limits, workability and studies (docs/formats/study.md, "Outputs").
#pragma once

#include <string>

#include "climate/climate.hpp"
#include "core/csv.hpp"
#include "core/output_folder.hpp"
#include "study/run_study.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::report {

/// limiting_hs.csv: heading_deg, tz_s, criterion, limiting_hs_m, resume_limiting_hs_m, status,
/// governing_criterion (criterion "all" is the set; governing_criterion names its limiting one).
[[nodiscard]] std::string limiting_hs_csv(const operability::LimitTable& table, csv::Precision precision = csv::Precision::full);

/// workability.csv: heading_deg, criterion, workability_pct, status.
[[nodiscard]] std::string workability_csv(const operability::LimitTable& table,
                                          const std::vector<std::vector<double>>& workability,
                                          csv::Precision precision = csv::Precision::full);

/// The policy as study tables name it: "fixed", "fixed over headings", "best", "geographic 45 deg true".
[[nodiscard]] std::string policy_label(const study::PolicyResult& policy, std::size_t heading_count);
/// Which heading governed how often, e.g. "180:62.0%;135:38.0%" (headings with a share only).
[[nodiscard]] std::string heading_share_text(const study::PolicyResult& policy);

/// Writes a whole study: per vessel a folder with limiting_hs.csv, workability.csv,
/// workability_over_headings.csv, job_states.csv and job tables per heading; at the top
/// study_summary.csv (one row per vessel x heading, and per vessel its heading policy's row),
/// study_ranking.csv, report.html with the charts also under plots/, and notes.txt
/// (docs/formats/study.md, "Outputs"). Numbers rounded to engineering precision unless `precision`
/// is full; notes name paths relative to the study file.
void write_study(const study::StudyResult& result, OutputFolder& out, csv::Precision precision = csv::Precision::engineering);

}  // namespace workability::report
