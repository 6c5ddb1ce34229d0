// Jobs at a limit on series climates (docs/method.md, "Job limits on series climates"): the
// series is counted with the limit among its class edges, chain and replay see the same
// workable steps, and the climate's own Hs classes do not change a replay at all.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "climate/io/climate_reader.hpp"
#include "climate/io/series_climate.hpp"
#include "climate/io/series_reader.hpp"
#include "core/error.hpp"
#include "jobs/job_runs.hpp"
#include "jobs/job_weather.hpp"
#include "jobs/replay.hpp"
#include "job_fixtures.hpp"
#include "metocean_fixtures.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::jobs;
using namespace workability::climate::series;
using workability::test::job_of;
using workability::test::read_nora3;

namespace {

climate::Climate series_climate(const TimeSeries& s, const std::vector<double>& classes, const std::string& name) {
  SeriesClimateOptions o;
  o.name = name;
  o.class_limits_m = classes;
  o.monthly = true;
  o.time_step_s = 7200;
  const auto dir = test::temporary_folder(name);
  for (const auto& [file, text] : series_climate_files(estimate_series_climate(s, o))) test::write_file(dir / file, text);
  return climate::read_climate(dir.string());
}

}  // namespace

TEST(SeriesJobs, ChangingTheClimatesHsClassesDoesNotChangeAReplayOrTheChain) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const TimeSeries s = read_nora3();
  const auto a = series_climate(s, {0.0, 1.0, 2.0, 3.0, 4.0}, "nora3_classes_a");
  const auto b = series_climate(s, {0.0, 0.5, 1.5, 2.5, 3.5}, "nora3_classes_b");
  ASSERT_FALSE(a.series_file.empty());
  JobRequest request;
  request.methods = {JobMethod::exact, JobMethod::replay};
  request.start_months = {1, 7};
  const Progress quiet{true};
  const auto wa = weather_at_limits(a, 1.6, 1.3, true), wb = weather_at_limits(b, 1.6, 1.3, true);
  const auto ja = job_on_weather(job_of(240.0), wa, "t"), jb = job_on_weather(job_of(240.0), wb, "t");
  const auto ra = run_job(ja, wa, request, quiet, "a"), rb = run_job(jb, wb, request, quiet, "b");
  ASSERT_EQ(ra.size(), 4u);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].method, rb[i].method);
    EXPECT_EQ(ra[i].mean_h, rb[i].mean_h) << i;
    EXPECT_EQ(ra[i].distribution.pmf, rb[i].distribution.pmf) << i;
    EXPECT_EQ(ra[i].realisations, rb[i].realisations) << i;
  }
  EXPECT_EQ(wa.workable_fraction, wb.workable_fraction);
}

TEST(SeriesJobs, ChainAndReplaySeeTheSameWorkableSteps) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const TimeSeries s = read_nora3();
  SeriesWeatherOptions o;
  o.source = "nora3";
  const double stop = 1.6, resume = 1.3;
  const auto w = weather_from_series(s, std::vector<double>(s.size(), stop), std::vector<double>(s.size(), resume), o);
  // Independent count: steps with Hs below the limits, from the series itself.
  std::size_t valid = 0, below_stop = 0, below_resume = 0, chain_stop = 0, chain_resume = 0;
  for (std::size_t t = 0; t < s.size(); ++t)
    if (s.hs_m[t]) {
      ++valid;
      below_stop += *s.hs_m[t] < stop;
      below_resume += *s.hs_m[t] < resume;
    }
  for (const auto& seg : w.history->segments)
    for (const int state : seg.states) {
      chain_stop += w.stop_workable[static_cast<std::size_t>(state)];
      chain_resume += w.resume_workable[static_cast<std::size_t>(state)];
    }
  EXPECT_EQ(chain_stop, below_stop);
  EXPECT_EQ(chain_resume, below_resume);
  EXPECT_DOUBLE_EQ(w.workable_fraction, static_cast<double>(below_stop) / static_cast<double>(valid));
  // The counted chain's stationary workable fraction is the data's, up to the record's ends: the
  // counts balance within one transition per state, and a slowly mixing hourly chain turns that
  // into a shift of its stationary distribution of up to 1 % (0.7 % here).
  const Eigen::VectorXd pi = climate::stationary_distribution(w.chain.transition);
  double f = 0.0;
  for (std::size_t i = 0; i < w.stop_workable.size(); ++i) f += w.stop_workable[i] ? pi(static_cast<Eigen::Index>(i)) : 0.0;
  EXPECT_NEAR(f, w.workable_fraction, 0.01);
  for (const auto& n : w.notes) std::printf("NOTE %s\n", n.c_str());
  // And the 240 h job by the chain and by replay of the same steps agree on the mean within 5 %.
  JobRequest request;
  request.methods = {JobMethod::exact, JobMethod::replay};
  const auto runs = run_job(job_on_weather(job_of(240.0), w, "t"), w, request, Progress{true}, "nora3");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NEAR(runs[0].mean_h, runs[1].mean_h, 0.05 * runs[1].mean_h);
}

TEST(SeriesJobs, ClimateFromSeriesWritesEachStatesMeanTzAndTheSeries) {
  WORKABILITY_REQUIRE_SHARED(test::nora3_file);
  const TimeSeries s = read_nora3();
  const auto c = series_climate(s, {0.0, 1.0, 2.0, 3.0}, "nora3_tz_per_state");
  // Independent: the block means of the 2 h steps, then the mean Tz per class.
  const TimeSeries two = resample(s, 7200, ResampleRule::block_mean);
  std::vector<double> sum(4, 0.0), count(4, 0.0);
  for (std::size_t t = 0; t < two.size(); ++t) {
    if (!two.hs_m[t] || !two.tz_s[t]) continue;
    const double h = *two.hs_m[t];
    const std::size_t k = h < 1.0 ? 0 : h < 2.0 ? 1 : h < 3.0 ? 2 : 3;
    sum[k] += *two.tz_s[t];
    count[k] += 1.0;
  }
  ASSERT_EQ(c.states.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(c.states[k].tz_s);
    EXPECT_NEAR(*c.states[k].tz_s, sum[k] / count[k], 1e-9 * sum[k] / count[k]) << k;
  }
  const TimeSeries back = climate_series(c);
  ASSERT_EQ(back.size(), two.size());
  for (std::size_t t = 0; t < two.size(); t += 97) {
    ASSERT_TRUE(back.hs_m[t]);
    EXPECT_NEAR(*back.hs_m[t], *two.hs_m[t], 1e-9 * *two.hs_m[t]);
    EXPECT_NEAR(*back.tz_s[t], *two.tz_s[t], 1e-9 * *two.tz_s[t]);
  }
}
