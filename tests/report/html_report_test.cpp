// The tender study's report (reports/tender-dsv.toml; docs/formats/study.md, "report.html"):
// the page and every chart are well-formed XML, each chart has its data, the standalone plots
// are the inline ones, and the ranking and the heading policy hold what they claim.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include <fmt/format.h>
#include <sstream>

#include "core/output_folder.hpp"
#include "core/text_file.hpp"
#include "report/html_report.hpp"
#include "report/study_report.hpp"
#include "study/ranking.hpp"
#include "study/run_study.hpp"
#include "test_support.hpp"
#include "xml_check.hpp"

using namespace workability;

namespace {

struct Tender {
  study::StudyResult result;
  std::filesystem::path out;
};

const Tender& tender() {
  static const Tender t = [] {
    Tender x;
    x.result = study::run_study(study::read_study((test::source_dir() / "reports/tender-dsv.toml").string()), Progress{true});
    x.out = test::temporary_folder("tender_report");
    std::filesystem::remove_all(x.out);
    OutputFolder folder(x.out.string());
    report::write_study(x.result, folder);
    folder.commit();
    return x;
  }();
  return t;
}

// The <svg> elements of a page, outermost only (a chart nests one svg as its plot viewport).
std::vector<std::string> charts_in(const std::string& html) {
  std::vector<std::string> out;
  for (std::size_t at = html.find("<figure>"); at != std::string::npos; at = html.find("<figure>", at + 1)) {
    const std::size_t begin = html.find("<svg", at), end = html.find("</figure>", at);
    const std::size_t close = html.rfind("</svg>", end);
    out.push_back(html.substr(begin, close + 6 - begin));
  }
  return out;
}

}  // namespace

TEST(HtmlReport, ThePageAndEveryChartAreWellFormedAndEveryChartHasItsData) {
  const auto& t = tender();
  const std::string html = test::read_file(t.out / "report.html");
  const auto error = test::xml_error(html);
  ASSERT_FALSE(error) << *error;
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const char* fetch : {"href=", "src=", "url(", "@import"})
    EXPECT_EQ(html.find(fetch), std::string::npos) << "nothing fetched from anywhere: " << fetch;
  const auto charts = charts_in(html);
  // CDF, P50/P90 by month, polar, and per vessel limiting Hs and governing criterion.
  ASSERT_EQ(charts.size(), 3u + 2u * t.result.vessels.size());
  const auto plots = report::study_plots(t.result);
  ASSERT_EQ(plots.size(), charts.size());
  for (std::size_t i = 0; i < charts.size(); ++i) {
    SCOPED_TRACE(plots[i].file);
    const auto e = test::xml_error(charts[i]);
    ASSERT_FALSE(e) << *e;
    EXPECT_NE(html.find(plots[i].svg), std::string::npos) << "the inline chart is the standalone one";
    const std::string file = test::read_file(t.out / "plots" / plots[i].file);
    EXPECT_FALSE(test::xml_error(file)) << "standalone file";
    EXPECT_NE(file.find(plots[i].svg), std::string::npos);
    // Data: the marks inside the plot area (the nested viewport of an XY chart or a strip; the
    // whole polar chart), not the background, axes or legend.
    const bool nested = test::count_elements(charts[i], "svg") == 2;
    const std::size_t from = nested ? charts[i].find("<svg", 1) : 0;
    const std::string area = charts[i].substr(from, nested ? charts[i].find("</svg>") - from : std::string::npos);
    const std::size_t marks = test::count_elements(area, "path") + test::count_elements(area, "polyline") +
                              test::count_elements(area, "rect") + test::count_elements(area, "circle");
    EXPECT_GE(marks, 2u) << "a chart without its data";
  }
  // The CDF chart has one line per vessel; the limiting-Hs charts a bubble per occupied scatter cell.
  std::size_t occupied = 0;
  const auto& p = t.result.scatter_climate->scatter->probability;
  for (Eigen::Index i = 0; i < p.size(); ++i) occupied += p.data()[i] > 0.0;
  EXPECT_GE(test::count_elements(charts[3], "circle"), occupied);
  for (const auto& v : t.result.vessels) {
    EXPECT_NE(charts[0].find(v.name), std::string::npos) << "CDF legend names " << v.name;
    EXPECT_NE(html.find(v.name + "_limiting_hs.svg"), std::string::npos);
  }
  // The answer comes first, the assumptions name the climate, the cost model and the penalty.
  EXPECT_LT(html.find("The answer"), html.find("Charts"));
  EXPECT_NE(html.find("restart-delay of 24 h per interruption"), std::string::npos);
  EXPECT_NE(html.find("northsea-nora3-2000"), std::string::npos);
  EXPECT_NE(html.find("monthly rows are the all-months row"), std::string::npos);
  EXPECT_NE(html.find("Heading policy of dsv-110: best: turns to whichever of the headings allows work"), std::string::npos);
}

TEST(HtmlReport, TheRankingOrdersTheVesselsByTheirP90CostAndTheBestPolicyBeatsEveryHeading) {
  const auto& t = tender();
  const auto& r = t.result;
  EXPECT_EQ(r.spec.rank_by, study::RankBy::p90_cost);
  const auto ranking = study::rank_vessels(r);
  ASSERT_EQ(ranking.size(), 12u * r.vessels.size());
  for (std::size_t k = 0; k + 1 < ranking.size(); ++k) {
    if (ranking[k].start_month != ranking[k + 1].start_month) continue;
    EXPECT_LE(ranking[k].value, ranking[k + 1].value);
    EXPECT_NEAR(*ranking[k].margin, ranking[k + 1].value - ranking[k].value, 1e-6);
  }
  for (const auto& v : r.vessels) {
    ASSERT_TRUE(v.policy.workability);
    for (std::size_t ih = 0; ih < r.spec.heading_rad.size(); ++ih)
      EXPECT_GE(*v.policy.workability, v.workability.back()[ih]) << v.name << " heading " << ih;
    // The best policy's job is no longer than any heading's, month by month (P90 and mean).
    const auto& best = *v.policy.job;
    for (const auto& hj : v.jobs)
      for (std::size_t i = 0; i < hj.runs.size(); ++i) {
        EXPECT_LE(best.runs[i].mean_h, hj.runs[i].mean_h * (1 + 1e-9));
        EXPECT_LE(jobs::quantile_h(best.runs[i].distribution, 0.9), jobs::quantile_h(hj.runs[i].distribution, 0.9));
      }
    // Costs by Monte Carlo (standby below the day rate, with a penalty and a cost per interruption).
    ASSERT_EQ(best.costs.size(), best.runs.size());
    EXPECT_EQ(best.costs.front().method, "monte-carlo");
    const std::string csv = test::read_file(t.out / "study_ranking.csv");
    EXPECT_NE(csv.find("start_month,rank,vessel,policy,objective,value_cost"), std::string::npos);
  }
}

TEST(HtmlReport, FixedOverHeadingsIsTheMixtureOfTheHeadingsJobs) {
  const auto r = study::run_study(study::read_study((test::source_dir() / "reports/default.toml").string()), Progress{true});
  for (const auto& v : r.vessels) {
    ASSERT_TRUE(v.policy.job);
    double mean = 0.0, waiting = 0.0, workability = 0.0;
    for (std::size_t ih = 0; ih < v.jobs.size(); ++ih) {
      mean += r.spec.heading_weight[ih] * v.jobs[ih].runs.front().mean_h;
      waiting += r.spec.heading_weight[ih] * v.jobs[ih].runs.front().distribution.mean_waiting_h;
      workability += r.spec.heading_weight[ih] * v.workability.back()[ih];
    }
    EXPECT_NEAR(v.policy.job->runs.front().mean_h, mean, 1e-9 * mean);
    EXPECT_NEAR(v.policy.job->runs.front().distribution.mean_waiting_h, waiting, 1e-9 * waiting);
    EXPECT_NEAR(*v.policy.workability, workability, 1e-12);
    EXPECT_EQ(v.policy.share, r.spec.heading_weight);
  }
}

// The tender's operation (operations/dsv-lift-and-dive.toml): each vessel's steps take its own
// limits, the vessel with the higher limits is never slower, and the page's P50 / P90 table and
// study_operation_summary.csv hold the runs' own figures.
TEST(HtmlReport, TheOperationSectionHoldsEachVesselsOwnLimitsAndDurations) {
  const auto& t = tender();
  const auto& vessels = t.result.vessels;
  ASSERT_EQ(vessels.size(), 2u);
  for (const auto& v : vessels) {
    ASSERT_TRUE(v.operation) << v.name;
    ASSERT_EQ(v.operation->runs.size(), 12u);
    EXPECT_DOUBLE_EQ(v.operation->operation.steps[1].limit_hs_m, 2.5);  // the set-up's given limit
  }
  const auto& a = *vessels[0].operation;  // dsv-80-tank
  const auto& b = *vessels[1].operation;  // dsv-110
  const bool b_higher = b.operation.steps[2].limit_hs_m > a.operation.steps[2].limit_hs_m &&
                        b.operation.steps[3].limit_hs_m >= a.operation.steps[3].limit_hs_m;
  ASSERT_TRUE(b_higher) << "dsv-110's limits are the higher ones on this climate";
  for (std::size_t m = 0; m < 12; ++m) EXPECT_LE(b.runs[m].mean_h, a.runs[m].mean_h * (1 + 1e-12)) << "month " << m + 1;
  const std::string html = test::read_file(t.out / "report.html");
  EXPECT_LT(html.find("The operation"), html.find("Charts"));
  const auto c = operations::conditional(b.runs[0].distribution);
  EXPECT_NE(html.find(fmt::format("<td class=\"n\">{:.1f}</td><td class=\"n\">{:.1f}</td>", jobs::quantile_h(c, 0.5),
                                  jobs::quantile_h(c, 0.9))), std::string::npos);
  const std::string csv = test::read_file(t.out / "study_operation_summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 24);
  EXPECT_NE(csv.find("lift_limit_hs_m,diving_limit_hs_m"), std::string::npos);
}

TEST(HtmlReport, VesselsThatTieForFirstAreSaidToTieNotToWin) {
  // The same ship at the same berth under two names: every start month is a tie, and the answer
  // says so once, with the months, instead of naming a winner "0.0 % below" the other.
  const auto dir = test::temporary_folder("tie_report");
  const auto f = test::write_file(
      dir / "tie.toml",
      fmt::format("name = 'tie'\ncriteria = '{0}/criteria/sea21-container.toml'\nheadings_deg = [150]\n"
                  "[moored]\ntz_s = [4.0, 6.0]\nhs_m = [0.5, 1.0]\nduration_h = 0.05\ncheck_points = 0\n"
                  "[[vessel]]\nname = 'a'\nfolder = '{0}/vessels/container-294'\nberth = '{0}/berths/container-nylon.toml'\n"
                  "[[vessel]]\nname = 'b'\nfolder = '{0}/vessels/container-294'\nberth = '{0}/berths/container-nylon.toml'\n"
                  "[job]\nclimate = '{0}/climates/northsea-nora3-2000'\nhours = 12\npenalty = 'none'\nmethod = 'exact'\n"
                  "start_month = [1, 7]\n",
                  test::source_dir().string()));
  const auto r = study::run_study(study::read_study(f.string()), Progress{true});
  const auto out = dir / "out";
  std::filesystem::remove_all(out);
  OutputFolder folder(out.string());
  report::write_study(r, folder);
  folder.commit();
  const std::string html = read_text_file((out / "report.html").string());
  EXPECT_EQ(html.find("has the lowest"), std::string::npos);
  EXPECT_NE(html.find("a and b tie on P90 duration for starts in Jan, Jul"), std::string::npos);
}
