// A sweep (docs/sweep.md) against the study it sweeps: at each site its rows are the study's own
// job rows with that site as the study's job climate (a second path through the same engine,
// from a study file written per site), a bad site is reported and the others complete, and the
// rows do not depend on the thread count.
#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "climate/io/series_climate.hpp"
#include "climate/io/series_reader.hpp"
#include "study/run_study.hpp"
#include "study/sweep.hpp"
#include "study/vessel_responses.hpp"
#include "waves/spectrum.hpp"
#include "test_support.hpp"

namespace wk = workability;
namespace st = workability::study;

namespace {

// A one-vessel study of dsv-80 on the MARIN motion criteria with a 120 h job, its climate
// replaced per site; paths absolute so that it runs from a temporary folder.
std::string study_text(const std::string& climate) {
  const std::string root = wk::test::source_dir().string();
  return "name = \"sweep-test\"\ncriteria = \"" + root + "/criteria/marin-dsv-motions.toml\"\nheadings_deg = [180, 90]\n"
         "[spectrum]\nshape = \"pierson-moskowitz\"\n[[vessel]]\nname = \"dsv-80\"\nfolder = \"" + root + "/vessels/dsv-80\"\n"
         "[job]\nclimate = \"" + climate + "\"\nhours = 120\npenalty = \"restart-delay:12\"\nmethod = \"exact\"\n";
}

}  // namespace

TEST(Sweep, EachSitesRowsAreTheStudysJobRowsOnThatSiteAndABadSiteIsReported) {
  const auto dir = wk::test::temporary_folder("sweep_rows");
  const std::string root = wk::test::source_dir().string();
  const std::string marin = root + "/climates/northsea-marin1986", nora3 = root + "/climates/northsea-nora3-2000";
  wk::test::write_file(dir / "study.toml", study_text(marin));
  wk::test::write_file(dir / "sweep.toml", "name = \"t\"\nstudy = \"study.toml\"\n"
                                           "[[site]]\nname = \"marin\"\nclimate = \"" + marin + "\"\n"
                                           "[[site]]\nname = \"no-such-site\"\nclimate = \"" + root + "/climates/absent\"\n"
                                           "[[site]]\nname = \"nora3\"\nclimate = \"" + nora3 + "\"\n");
  const st::SweepSpec spec = st::read_sweep((dir / "sweep.toml").string());
  ASSERT_EQ(spec.sites.size(), 3u);
  const st::SweepResult r = st::run_sweep(spec, 2, wk::Progress{true});
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].site, 1u);
  EXPECT_NE(r.failures[0].reason.find("absent"), std::string::npos) << r.failures[0].reason;
  ASSERT_EQ(r.rows.size(), 4u);  // 2 good sites x 2 headings x 1 run

  for (const auto& [site, climate] : {std::pair<std::size_t, std::string>{0, marin}, {2, nora3}}) {
    wk::test::write_file(dir / "one.toml", study_text(climate));
    const st::StudyResult study = st::run_study(st::read_study((dir / "one.toml").string()), wk::Progress{true});
    const auto& jobs = study.vessels.at(0).jobs;
    ASSERT_EQ(jobs.size(), 2u);
    for (const auto& row : r.rows) {
      if (row.site != site) continue;
      const auto& job = std::abs(row.heading_deg - 180.0) < 1e-9 ? jobs[0] : jobs[1];
      const auto& run = job.runs.at(0);
      EXPECT_DOUBLE_EQ(row.mean_h, run.mean_h);
      EXPECT_DOUBLE_EQ(row.p90_h, wk::jobs::quantile_h(run.distribution, 0.9));
      EXPECT_DOUBLE_EQ(row.job_limit_hs_m, job.limit.stop_hs_m);
      EXPECT_EQ(row.limit_criterion, job.limit_criterion);
    }
  }
  // The North Sea of MARIN's 1986 chain is rougher than NORA3's 2000: the same job takes longer.
  EXPECT_GT(r.rows[0].mean_h, r.rows[2].mean_h);

  const st::SweepResult one = st::run_sweep(spec, 1, wk::Progress{true});
  ASSERT_EQ(one.rows.size(), r.rows.size());
  for (std::size_t i = 0; i < r.rows.size(); ++i) EXPECT_EQ(one.rows[i].mean_h, r.rows[i].mean_h);
}

TEST(Sweep, AFileWithBadSiteNamesOrNoSitesIsRefused) {
  const auto dir = wk::test::temporary_folder("sweep_refused");
  const std::string root = wk::test::source_dir().string();
  wk::test::write_file(dir / "study.toml", study_text(root + "/climates/northsea-marin1986"));
  const auto refuse = [&](const std::string& name, const std::string& text) {
    wk::test::write_file(dir / (name + ".toml"), text);
    return wk::test::input_error_message([&] { (void)st::read_sweep((dir / (name + ".toml")).string()); });
  };
  const std::string site = "[[site]]\nname = \"a\"\nclimate = \"" + root + "/climates/northsea-marin1986\"\n";
  EXPECT_NE(refuse("twice", "study = \"study.toml\"\n" + site + site).find("named twice"), std::string::npos);
  EXPECT_NE(refuse("path", "study = \"study.toml\"\n[[site]]\nname = \"../x\"\nclimate = \"c\"\n").find("site[0].name"), std::string::npos);
  EXPECT_NE(refuse("none", "study = \"study.toml\"\n").find("no sites"), std::string::npos);
  EXPECT_NE(refuse("unknown", "study = \"study.toml\"\nsites = 3\n" + site).find("sites"), std::string::npos);
}

TEST(Sweep, ASeriesSiteGivesTheRowsOfItsClimateFolderAndLeavesNothingBehind) {
  // The NORA3 record of 2000 as a series site, against the same record made a climate folder
  // first (as `climate-from-series --input nora3.toml --classes ... --dt 2h --monthly` writes it)
  // and swept as a climate site; replay runs from the series too.
  const std::string record = "metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";
  WORKABILITY_REQUIRE_SHARED(record);
  namespace series = wk::climate::series;
  const auto dir = wk::test::temporary_folder("sweep_series");
  const std::string root = wk::test::source_dir().string();
  std::string study = study_text(root + "/climates/northsea-marin1986");
  study.replace(study.find("method = \"exact\""), 16, "method = \"exact+replay\"");
  wk::test::write_file(dir / "study.toml", study);
  wk::test::write_file(dir / "nora3.toml", "file = \"" + (wk::test::shared_data() / record).string() +
                                               "\"\nhs_column = \"hs\"\ntz_column = \"tm2\"\ntp_column = \"tp\"\n");
  wk::test::write_file(dir / "broken.toml", "file = \"" + (dir / "absent.csv").string() + "\"\nhs_column = \"hs\"\ntz_column = \"tm2\"\n");
  wk::test::write_file(dir / "tp-only.toml", "file = \"" + (wk::test::shared_data() / record).string() +
                                                 "\"\nhs_column = \"hs\"\ntp_column = \"tp\"\n");
  const std::string classes = "classes = [0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4]\n";
  wk::test::write_file(dir / "sweep.toml", "study = \"study.toml\"\n[series_climate]\n" + classes +
                                               "time_step_h = 2\nmonthly = true\n"
                                               "[[site]]\nname = \"nora3\"\nseries = \"nora3.toml\"\n"
                                               "[[site]]\nname = \"broken\"\nseries = \"broken.toml\"\n"
                                               "[[site]]\nname = \"tp-only\"\nseries = \"tp-only.toml\"\n");
  const st::SweepSpec spec = st::read_sweep((dir / "sweep.toml").string());
  ASSERT_TRUE(spec.series_climate.has_value());
  const st::SweepResult r = st::run_sweep(spec, 2, wk::Progress{true});
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_NE(r.failures[0].reason.find("absent.csv"), std::string::npos) << r.failures[0].reason;
  // Tp is not taken for Tz: the site fails, naming its manifest.
  EXPECT_NE(r.failures[1].reason.find("tp-only.toml: tz_column: the series names no Tz column"), std::string::npos)
      << r.failures[1].reason;
  ASSERT_EQ(r.rows.size(), 4u);  // 2 headings x (exact, replay)

  // The climate folder, written from the same record and options by the stage climate-from-series uses.
  series::SeriesReadOptions read;
  read.columns.hs = "hs";
  read.columns.tz = "tm2";
  read.columns.tp = "tp";
  series::SeriesClimateOptions options = *spec.series_climate;
  options.name = "nora3";
  const auto estimate = series::estimate_series_climate(series::read_csv_series((wk::test::shared_data() / record).string(), read), options);
  std::filesystem::create_directories(dir / "nora3-climate");
  for (const auto& [name, text] : series::series_climate_files(estimate)) wk::test::write_file(dir / "nora3-climate" / name, text);
  wk::test::write_file(dir / "folder.toml", "study = \"study.toml\"\n[[site]]\nname = \"nora3\"\nclimate = \"nora3-climate\"\n");
  const st::SweepResult f = st::run_sweep(st::read_sweep((dir / "folder.toml").string()), 2, wk::Progress{true});
  ASSERT_EQ(f.rows.size(), r.rows.size());
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    EXPECT_EQ(r.rows[i].method, f.rows[i].method);
    EXPECT_DOUBLE_EQ(r.rows[i].mean_h, f.rows[i].mean_h) << i;
    EXPECT_DOUBLE_EQ(r.rows[i].p90_h, f.rows[i].p90_h) << i;
    EXPECT_DOUBLE_EQ(r.rows[i].job_limit_hs_m, f.rows[i].job_limit_hs_m) << i;
  }
  EXPECT_GT(r.rows[0].mean_h, 120.0);
  // Every scratch folder of this process is gone.
  const std::string prefix = "workability-sweep-" + std::to_string(::getpid()) + "-";
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    EXPECT_NE(e.path().filename().string().rfind(prefix, 0), 0u) << e.path();
}

TEST(Sweep, SeriesSitesAndTheirOptionsAreRefusedWhenIncomplete) {
  const auto dir = wk::test::temporary_folder("sweep_series_refused");
  const std::string root = wk::test::source_dir().string();
  wk::test::write_file(dir / "study.toml", study_text(root + "/climates/northsea-marin1986"));
  const auto refuse = [&](const std::string& name, const std::string& text) {
    wk::test::write_file(dir / (name + ".toml"), "study = \"study.toml\"\n" + text);
    return wk::test::input_error_message([&] { (void)st::read_sweep((dir / (name + ".toml")).string()); });
  };
  const std::string series_site = "[[site]]\nname = \"a\"\nseries = \"a.toml\"\n";
  const std::string climate_site = "[[site]]\nname = \"b\"\nclimate = \"" + root + "/climates/northsea-marin1986\"\n";
  EXPECT_NE(refuse("both", "[[site]]\nname = \"a\"\nseries = \"a.toml\"\nclimate = \"c\"\n").find("not both or neither"), std::string::npos);
  EXPECT_NE(refuse("neither", "[[site]]\nname = \"a\"\n").find("not both or neither"), std::string::npos);
  EXPECT_NE(refuse("no-options", series_site).find("need [series_climate]"), std::string::npos);
  EXPECT_NE(refuse("no-series", "[series_climate]\nclasses = [0, 1]\n" + climate_site).find("no site is a series"), std::string::npos);
  EXPECT_NE(refuse("first", "[series_climate]\nclasses = [0.5, 1]\n" + series_site).find("series_climate.classes"), std::string::npos);
  EXPECT_NE(refuse("order", "[series_climate]\nclasses = [0, 2, 1]\n" + series_site).find("must ascend"), std::string::npos);
  EXPECT_NE(refuse("step", "[series_climate]\nclasses = [0, 1]\ntime_step_h = 0\n" + series_site).find("time_step_h"), std::string::npos);
  EXPECT_NE(refuse("key", "[series_climate]\nclasses = [0, 1]\ndt = 2\n" + series_site).find("dt"), std::string::npos);
  EXPECT_NE(refuse("chain", "[series_climate]\nclasses = [0, 1]\nchain = \"bayes\"\n" + series_site).find("bayes"), std::string::npos);
}

TEST(Sweep, TheBestHeadingPolicyGivesTheStudysPolicyRows) {
  const auto dir = wk::test::temporary_folder("sweep_best");
  const std::string root = wk::test::source_dir().string();
  const std::string nora3 = root + "/climates/northsea-nora3-2000";
  std::string study = study_text(nora3);
  study.replace(study.find("headings_deg"), 0, "heading_policy = \"best\"\n");
  wk::test::write_file(dir / "study.toml", study);
  wk::test::write_file(dir / "sweep.toml", "study = \"study.toml\"\n[[site]]\nname = \"nora3\"\nclimate = \"" + nora3 + "\"\n");
  const st::SweepSpec spec = st::read_sweep((dir / "sweep.toml").string());
  const st::SweepResult r = st::run_sweep(spec, 2, wk::Progress{true});
  ASSERT_EQ(r.rows.size(), 3u);  // headings 180 and 90, then the policy
  const auto& policy = r.rows[2];
  EXPECT_EQ(policy.policy, wk::operability::HeadingPolicy::best);
  EXPECT_TRUE(std::isnan(policy.heading_deg));
  const st::StudyResult own = st::run_study(st::read_study((dir / "study.toml").string()), wk::Progress{true});
  const auto& job = *own.vessels.at(0).policy.job;
  EXPECT_DOUBLE_EQ(policy.mean_h, job.runs.at(0).mean_h);
  EXPECT_DOUBLE_EQ(policy.p90_h, wk::jobs::quantile_h(job.runs.at(0).distribution, 0.9));
  EXPECT_DOUBLE_EQ(policy.job_limit_hs_m, job.limit.stop_hs_m);
  // The envelope of the headings' limits is at least each heading's: never a longer job.
  EXPECT_LE(policy.mean_h, std::min(r.rows[0].mean_h, r.rows[1].mean_h) + 1e-9);
  EXPECT_GE(policy.job_limit_hs_m, std::max(r.rows[0].job_limit_hs_m, r.rows[1].job_limit_hs_m) - 1e-9);
}

TEST(Sweep, AnOperationRunsAtEverySiteAsTheStudyRunsItThere) {
  // A study with [operation] and no [job]: at each site, each vessel's operation rows are the
  // study's own with that site as its operation climate, step limits included.
  const auto dir = wk::test::temporary_folder("sweep_operation");
  const std::string root = wk::test::source_dir().string();
  const auto study_with = [&](const std::string& climate) {
    return "name = \"sweep-operation\"\ncriteria = \"" + root + "/criteria/marin-dsv-motions.toml\"\nheadings_deg = [180, 150]\n"
           "[spectrum]\nshape = \"pierson-moskowitz\"\n[[vessel]]\nname = \"dsv-80\"\nfolder = \"" + root + "/vessels/dsv-80\"\n"
           "[operation]\nclimate = \"" + climate + "\"\nfile = \"" + root + "/operations/dsv-lift-and-dive.toml\"\nmethod = \"exact\"\n";
  };
  const std::string marin = root + "/climates/northsea-marin1986", nora3 = root + "/climates/northsea-nora3-2000";
  wk::test::write_file(dir / "study.toml", study_with(marin));
  wk::test::write_file(dir / "sweep.toml", "study = \"study.toml\"\n[[site]]\nname = \"marin\"\nclimate = \"" + marin +
                                               "\"\n[[site]]\nname = \"nora3\"\nclimate = \"" + nora3 + "\"\n");
  const st::SweepSpec spec = st::read_sweep((dir / "sweep.toml").string());
  const st::SweepResult r = st::run_sweep(spec, 2, wk::Progress{true});
  EXPECT_TRUE(r.rows.empty());
  ASSERT_TRUE(r.failures.empty()) << r.failures[0].reason;
  ASSERT_EQ(r.operation_rows.size(), 2u);  // 2 sites x 1 vessel x 1 run
  for (const auto& [site, climate] : {std::pair<std::size_t, std::string>{0, marin}, {1, nora3}}) {
    wk::test::write_file(dir / "one.toml", study_with(climate));
    const st::StudyResult study = st::run_study(st::read_study((dir / "one.toml").string()), wk::Progress{true});
    const auto& op = *study.vessels.at(0).operation;
    const auto& run = op.runs.at(0);
    const auto& row = r.operation_rows.at(site);
    EXPECT_EQ(row.site, site);
    EXPECT_DOUBLE_EQ(row.mean_h, run.mean_h);
    EXPECT_DOUBLE_EQ(row.p90_h, wk::jobs::quantile_h(wk::operations::conditional(run.distribution), 0.9));
    EXPECT_DOUBLE_EQ(row.failed, run.distribution.failed);
    std::vector<double> limits;
    for (const auto& step : op.operation.steps)
      if (step.kind != wk::operations::StepKind::wait) limits.push_back(step.limit_hs_m);
    ASSERT_EQ(row.step_limit_hs_m.size(), limits.size());
    for (std::size_t k = 0; k < limits.size(); ++k) EXPECT_DOUBLE_EQ(row.step_limit_hs_m[k], limits[k]) << k;
  }
  // Shortest possible: transit, set-up, lift and diving back to back (6 + 12 + 24 + 96 h).
  EXPECT_GE(r.operation_rows[0].p10_h, 138.0);
  // MARIN's 1986 North Sea is rougher than NORA3's 2000: the operation takes longer there.
  EXPECT_GT(r.operation_rows[0].mean_h, r.operation_rows[1].mean_h);
}

TEST(Sweep, TheRollCacheIsBoundedAndGivesTheSameRaosAfterItIsEmptied) {
  // A sweep brings new sea states at every site; the vessel's cache of roll-linearised RAOs is
  // emptied when full (study/vessel_responses.cpp). A sea state asked for again after that is
  // computed again, and comes out the same.
  wk::study::VesselSpec v;
  v.name = "dsv-80-tank";
  v.path = (wk::test::source_dir() / "vessels/dsv-80-tank").string();
  const auto r = wk::study::vessel_responses(v, {3.141592653589793}, false);
  ASSERT_TRUE(static_cast<bool>(r.sea_state_raos));
  wk::waves::SpectrumParameters p;
  p.shape = wk::waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = 2.0;
  p.period_s = 9.0;
  const auto first = r.sea_state_raos(3.141592653589793, wk::waves::make_spectrum(p)).raos;
  for (int k = 0; k < 2100; ++k) {  // more distinct sea states than the cache holds
    p.hs_m = 0.5 + 0.001 * k;
    (void)r.sea_state_raos(3.141592653589793, wk::waves::make_spectrum(p));
  }
  p.hs_m = 2.0;
  const auto again = r.sea_state_raos(3.141592653589793, wk::waves::make_spectrum(p)).raos;
  ASSERT_EQ(again.rao.size(), first.rao.size());
  for (std::size_t i = 0; i < first.rao.size(); ++i) EXPECT_EQ(again.rao[i], first.rao[i]);
}
