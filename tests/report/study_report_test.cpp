// The report stage: golden study summaries of the shipped studies (docs/validation/study_*.csv,
// held to the code like every validation table), the limit table it writes read back by the
// workability stage, and the layouts of the job tables.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/csv.hpp"
#include "core/output_folder.hpp"
#include "report/job_report.hpp"
#include "report/study_report.hpp"
#include "study/run_study.hpp"
#include "test_support.hpp"
#include "workability/job_limits.hpp"

using namespace workability;

namespace {

// Runs a shipped study and returns the text of its study_summary.csv, every digit kept.
std::string study_summary(const std::string& study) {
  const auto spec = study::read_study((test::source_dir() / "reports" / (study + ".toml")).string());
  const auto result = study::run_study(spec, Progress{true});
  const auto out = test::temporary_folder("golden_" + study);
  std::filesystem::remove_all(out);
  OutputFolder folder(out.string());
  report::write_study(result, folder, csv::Precision::full);
  folder.commit();
  return test::read_file(out / "study_summary.csv");
}

}  // namespace

TEST(StudySummaryGolden, DefaultStudy) {
  test::check_or_update_validation_table("study_default.csv", study_summary("default"));
}

TEST(StudySummaryGolden, DsvMotionsStudy) {
  test::check_or_update_validation_table("study_dsv_motions.csv", study_summary("dsv-motions"));
}

TEST(StudySummaryGolden, DsvHydrodynamicsStudy) {
  test::check_or_update_validation_table("study_dsv_hydrodynamics.csv", study_summary("dsv-hydrodynamics"));
}

TEST(StudyReport, TheLimitTableItWritesIsReadBackAsTheSameSetLimits) {
  operability::LimitTable t;
  t.criteria = {"roll", "heave"};
  t.status_reason = {"", ""};
  t.heading_rad = {std::numbers::pi, std::numbers::pi / 2.0};
  t.period_s = {4.0, 6.5, 9.0};
  for (std::size_t ih = 0; ih < 2; ++ih)
    for (std::size_t ip = 0; ip < 3; ++ip)
      for (std::size_t ic = 0; ic < 2; ++ic) {
        const double h = 1.0 + 0.3 * static_cast<double>(ip) + 0.7 * static_cast<double>(ic) - 0.2 * static_cast<double>(ih);
        t.stop_hs_m.push_back(h);
        t.resume_hs_m.push_back(0.9 * h);
        t.status.push_back(operability::CellStatus::ok);
      }
  t.energy_outside_raos.assign(3, 0.0);
  const auto path = test::write_file(test::temporary_folder("limit_round_trip") / "limiting_hs.csv", report::limiting_hs_csv(t));
  const auto back = operability::read_limit_table(path.string());
  ASSERT_EQ(back.period_s, t.period_s);
  for (const double heading : {180.0, 90.0}) {
    const std::size_t ih = operability::heading_index(back, heading, path.string());
    const std::size_t jh = heading == 180.0 ? 0 : 1;
    for (std::size_t ip = 0; ip < 3; ++ip) {
      EXPECT_NEAR(back.set_stop_hs_m(ih, ip), t.set_stop_hs_m(jh, ip), 1e-9);
      EXPECT_NEAR(back.set_resume_hs_m(ih, ip), t.set_resume_hs_m(jh, ip), 1e-9);
    }
  }
}

TEST(JobReport, PlainLayoutWithoutStartMonthsAndAStartMonthColumnWithThem) {
  jobs::JobRun a;
  a.method = jobs::JobMethod::exact;
  a.distribution.time_step_h = 2.0;
  a.distribution.pmf = {0.25, 0.5, 0.25};  // 2, 4, 6 h
  a.mean_h = 4.0;
  a.std_h = std::sqrt(2.0);
  jobs::JobRun b = a;
  b.method = jobs::JobMethod::replay;
  b.realisations = 40;
  b.unresolved_tail = 0.2;
  const auto dir = test::temporary_folder("job_report_layouts");
  {
    OutputFolder out((dir / "plain").string());
    report::write_job_runs({a}, out, "");
    out.commit();
    const auto t = csv::read_file((dir / "plain/job_duration_summary.csv").string());
    EXPECT_EQ(t.header.front(), "method");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_DOUBLE_EQ(t.number(t.rows[0], t.column("p50_h")), 4.0);
    EXPECT_DOUBLE_EQ(t.number(t.rows[0], t.column("p90_h")), 6.0);
    const auto cdf = csv::read_file((dir / "plain/job_duration_cdf.csv").string());
    ASSERT_EQ(cdf.rows.size(), 3u);
    EXPECT_DOUBLE_EQ(cdf.number(cdf.rows[1], 1), 0.75);
  }
  {
    a.start_month = b.start_month = 7;
    OutputFolder out((dir / "monthly").string());
    report::write_job_runs({a, b}, out, "");
    out.commit();
    const auto t = csv::read_file((dir / "monthly/job_duration_summary.csv").string());
    EXPECT_EQ(t.header.front(), "start_month");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.text(t.rows[1], t.column("method")), "replay");
    EXPECT_EQ(t.text(t.rows[1], t.column("start_month")), "7");
    EXPECT_DOUBLE_EQ(t.number(t.rows[1], t.column("unresolved_tail_probability")), 0.2);
    const auto cdf = csv::read_file((dir / "monthly/job_duration_cdf_by_start_month.csv").string());
    EXPECT_EQ(cdf.rows.size(), 6u);
  }
}
