// A sweep (docs/sweep.md) against the study it sweeps: at each site its rows are the study's own
// job rows with that site as the study's job climate (a second path through the same engine,
// from a study file written per site), a bad site is reported and the others complete, and the
// rows do not depend on the thread count.
#include <cmath>

#include <gtest/gtest.h>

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
