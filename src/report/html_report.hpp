// The study as one page a person reads (docs/formats/study.md, "report.html"): the answer first
// (the ranking with P50/P90 duration and cost), then the charts (job-duration CDFs of all
// vessels, limiting Hs over the scatter diagram, workability by heading, P50/P90 by start
// month, the governing criterion), the tables, the assumptions and the notes. One file with
// inline SVG and no scripts or external resources; the same charts as standalone SVG files.
#pragma once

#include <string>
#include <vector>

#include "study/ranking.hpp"
#include "study/run_study.hpp"

namespace workability::report {

struct Plot {
  std::string file;     ///< under plots/, e.g. "job_duration_cdf.svg"
  std::string title;
  std::string caption;  ///< one sentence saying what to read from it
  std::string svg;
};

/// Every chart the study's results support (a chart without data is not made).
[[nodiscard]] std::vector<Plot> study_plots(const study::StudyResult& result);

/// report.html: the page, with the plots inline and `notes` (notes.txt's lines) at the end.
[[nodiscard]] std::string study_html(const study::StudyResult& result, const std::vector<study::RankedVessel>& ranking,
                                     const std::vector<Plot>& plots, const std::vector<std::string>& notes);

}  // namespace workability::report
