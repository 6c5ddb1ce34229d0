#include <gtest/gtest.h>

#include <cmath>

#include "climate/io/climate_reader.hpp"
#include "climate/rothkopf.hpp"
#include "climate/sea_state_paths.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

using namespace workability;
using namespace workability::climate;

namespace {
Climate northsea() { return read_climate((test::source_dir() / "climates/northsea-marin1986").string()); }
}  // namespace

TEST(Rothkopf, RoundTripOnTheShippedMarinMatrixReproducesItTo1e3) {
  const Climate c = northsea();
  const MarkovChain& chain = c.require_chain();
  // matrix -> frequencies and persistence -> matrix
  const Eigen::VectorXd f = stationary_distribution(chain.transition);
  const auto chars = threshold_characteristics(chain);
  Eigen::VectorXd flux(static_cast<Eigen::Index>(chars.size()));
  for (std::size_t k = 0; k < chars.size(); ++k) flux(static_cast<Eigen::Index>(k)) = chars[k].workable_periods_per_step;
  const MarkovChain rebuilt = rothkopf_chain(f, flux, chain.time_step_h, "round trip");
  // Compare with the matrix as printed (before the row-7 rescaling).
  const Eigen::MatrixXd printed = read_transition_matrix((test::source_dir() / "climates/northsea-marin1986/transition_matrix.csv").string());
  EXPECT_LT((rebuilt.transition - printed).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((rebuilt.transition - chain.transition).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Rothkopf, ShippedMatrixRow7IsRescaledAndSaidSo) {
  const Climate c = northsea();
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("row 7 summed to 0.999"), std::string::npos) << c.notes[0];
  EXPECT_NEAR(c.require_chain().transition.row(6).sum(), 1.0, 1e-15);
}

TEST(Rothkopf, TwoStateChainAgainstClosedForms) {
  // Two states, P(2|1) = a, P(1|2) = b: pi1 = b/(a+b); workable periods per step N = pi1 a;
  // sojourn in state 1 is geometric with mean 1/a steps and variance (1-a)/a^2.
  const double a = 0.1, b = 0.3, dt = 3.0;
  MarkovChain chain{dt, (Eigen::MatrixXd(2, 2) << 1 - a, a, b, 1 - b).finished()};
  const auto c = threshold_characteristics(chain).at(0);
  const double pi1 = b / (a + b);
  EXPECT_NEAR(c.workable_fraction, pi1, 1e-14);
  EXPECT_NEAR(c.workable_periods_per_step, pi1 * a, 1e-14);
  EXPECT_NEAR(c.workable_periods_per_year, pi1 * a * 8766.0 / dt, 1e-9);
  EXPECT_NEAR(*c.mean_workable_period_h, dt / a, 1e-12);
  EXPECT_NEAR(*c.std_workable_period_h, dt * std::sqrt(1 - a) / a, 1e-12);
  EXPECT_NEAR(*c.mean_downtime_period_h, dt / b, 1e-12);
  EXPECT_NEAR(*c.std_downtime_period_h, dt * std::sqrt(1 - b) / b, 1e-12);
  // Rothkopf from f and N gives the chain back.
  const auto back = rothkopf_chain((Eigen::VectorXd(2) << pi1, 1 - pi1).finished(),
                                   (Eigen::VectorXd(1) << pi1 * a).finished(), dt, "two-state");
  EXPECT_LT((back.transition - chain.transition).cwiseAbs().maxCoeff(), 1e-14);
  // The workable-period distribution is geometric: P(L = m) = (1-a)^(m-1) a.
  const auto d = workable_period_distribution(chain, 1, 1e-12);
  for (std::size_t m = 1; m <= 20; ++m) EXPECT_NEAR(d.pmf[m - 1], std::pow(1 - a, double(m - 1)) * a, 1e-14);
}

TEST(Rothkopf, CharacteristicsAgreeWithTheDistributionOfPeriods) {
  const MarkovChain chain = northsea().require_chain();
  for (const auto& c : threshold_characteristics(chain)) {
    const auto d = workable_period_distribution(chain, c.threshold_state, 1e-13);
    double m1 = 0, m2 = 0;
    for (std::size_t m = 1; m <= d.pmf.size(); ++m) {
      m1 += double(m) * d.pmf[m - 1];
      m2 += double(m * m) * d.pmf[m - 1];
    }
    EXPECT_NEAR(m1 * chain.time_step_h, *c.mean_workable_period_h, 1e-6 * *c.mean_workable_period_h);
    EXPECT_NEAR(std::sqrt(m2 - m1 * m1) * chain.time_step_h, *c.std_workable_period_h, 1e-5 * *c.std_workable_period_h);
  }
}

TEST(Rothkopf, InconsistentPersistenceIsAnErrorNamingTheState) {
  // State 2 would have to leave with probability 0.6 + 0.5 > 1 per step.
  const Eigen::VectorXd f = (Eigen::VectorXd(3) << 0.5, 0.1, 0.4).finished();
  const Eigen::VectorXd n = (Eigen::VectorXd(2) << 0.06, 0.05).finished();
  try {
    (void)rothkopf_chain(f, n, 2.0, "p.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.csv: state 2: persistence inconsistent"), std::string::npos) << e.what();
  }
}

TEST(SeaStatePaths, SojournTimesAreGeometric) {
  // P(stay > k steps) = P(i|i)^k for the lower states of the MARIN chain, from simulated paths.
  const MarkovChain chain = northsea().require_chain();
  const auto path = simulate_states(stationary_process(chain), 0, 2'000'000, 7, 0);
  for (int state = 0; state < 3; ++state) {
    // Sojourn lengths in `state` (memoryless, so the run at t = 0 counts too; the last,
    // unfinished run does not).
    std::vector<double> lengths;
    std::size_t run = 0;
    for (int s : path) {
      if (s == state) {
        ++run;
      } else if (run > 0) {
        lengths.push_back(double(run));
        run = 0;
      }
    }
    ASSERT_GT(lengths.size(), 1000u);
    const double pii = chain.transition(state, state);
    for (int k : {1, 3, 6}) {
      double count = 0;
      for (double l : lengths) count += l > k ? 1 : 0;
      const double p = count / double(lengths.size());
      const double expected = std::pow(pii, k);
      const double se = std::sqrt(expected * (1 - expected) / double(lengths.size()));
      EXPECT_NEAR(p, expected, 4 * se) << "state " << state + 1 << " k " << k;
    }
  }
}

TEST(ClimateReader, ReadsTheIacsScatterAndNormalisesItSayingSo) {
  const Climate c = read_climate((test::source_dir() / "climates/northatlantic-iacs-rec34").string());
  ASSERT_TRUE(c.scatter.has_value());
  EXPECT_EQ(c.scatter->probability.rows(), 17);
  EXPECT_EQ(c.scatter->probability.cols(), 18);
  EXPECT_NEAR(c.scatter->probability.sum(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.scatter->hs_lower_m.front(), 0.0);
  EXPECT_DOUBLE_EQ(c.scatter->hs_upper_m.front(), 1.0);
  EXPECT_DOUBLE_EQ(c.scatter->tz_lower_s.at(5), 6.0);
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("99999.8"), std::string::npos) << c.notes[0];
  EXPECT_THROW((void)c.require_chain(), InputError);
}

TEST(ClimateReader, TheShippedIacsNumbersMatchTheReferenceTable) {
  WORKABILITY_REQUIRE_SHARED("metocean/IACS_Rec34_NorthAtlantic_scatter_Hs_Tz.csv");
  std::vector<std::string> notes;
  const auto ours = read_scatter((test::source_dir() / "climates/northatlantic-iacs-rec34/scatter.csv").string(), "class-centre", notes);
  const auto ref = read_scatter((test::shared_data() / "metocean/IACS_Rec34_NorthAtlantic_scatter_Hs_Tz.csv").string(), "class-centre", notes);
  EXPECT_EQ((ours.probability - ref.probability).cwiseAbs().maxCoeff(), 0.0);
}

namespace {
std::string expect_climate_error(const std::string& name, const std::string& manifest,
                                 const std::vector<std::pair<std::string, std::string>>& files) {
  const auto dir = test::temporary_folder("climate_" + name);
  test::write_file(dir / "climate.toml", manifest);
  for (const auto& [f, text] : files) test::write_file(dir / f, text);
  try {
    (void)read_climate(dir.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
const std::string states2 = "state,hs_lower_m,hs_upper_m,frequency\n1,0,1,0.6\n2,1,,0.4\n";
const std::string manifest_matrix = "name='x'\ntime_step_h=3\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n";
}  // namespace

TEST(ClimateReader, BadInputGetsOneLineNamingFileAndField) {
  EXPECT_NE(expect_climate_error("rowsum", manifest_matrix, {{"s.csv", states2}, {"m.csv", "state,1,2\n1,0.9,0.05\n2,0.5,0.5\n"}})
                .find("m.csv: row 1 (from state 1): probabilities sum to 0.95"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("negative", manifest_matrix, {{"s.csv", states2}, {"m.csv", "state,1,2\n1,1.1,-0.1\n2,0.5,0.5\n"}})
                .find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("missing", manifest_matrix, {{"s.csv", states2}}).find("m.csv: no such file"), std::string::npos);
  EXPECT_NE(expect_climate_error("negh", manifest_matrix,
                                 {{"s.csv", "state,hs_lower_m,hs_upper_m\n1,-1,1\n2,1,\n"}, {"m.csv", "state,1,2\n1,0.9,0.1\n2,0.5,0.5\n"}})
                .find("negative wave height"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("nodt", "name='x'\n[states]\nfile='s.csv'\n[transition_matrix]\nfile='m.csv'\n",
                                 {{"s.csv", states2}, {"m.csv", "state,1,2\n1,0.9,0.1\n2,0.5,0.5\n"}})
                .find("field time_step_h: missing"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("freq", "name='x'\ntime_step_h=3\n[states]\nfile='s.csv'\n[persistence]\nfile='p.csv'\n",
                                 {{"s.csv", "state,hs_lower_m,hs_upper_m,frequency\n1,0,1,0.6\n2,1,,0.3\n"},
                                  {"p.csv", "threshold_state,mean_workable_period_h\n1,10\n"}})
                .find("frequencies of occurrence sum to 0.9"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("pers", "name='x'\ntime_step_h=3\n[states]\nfile='s.csv'\n[persistence]\nfile='p.csv'\n",
                                 {{"s.csv", states2}, {"p.csv", "threshold_state,workable_periods_per_year,mean_workable_period_h\n1,100,10\n"}})
                .find("inconsistent persistence"),
            std::string::npos);
  EXPECT_NE(expect_climate_error("unknown", "colour = 1\n" + manifest_matrix, {}).find("unknown key"), std::string::npos);
}

TEST(ClimateReader, PersistenceBuildsRothkopfsChain) {
  const auto dir = test::temporary_folder("climate_persistence");
  test::write_file(dir / "climate.toml", "name='x'\ntime_step_h=3\n[states]\nfile='s.csv'\n[persistence]\nfile='p.csv'\n");
  test::write_file(dir / "s.csv", states2);
  // 0.6 workable, mean workable period 30 h: N = 0.6 * 3 / 30 = 0.06 per step.
  test::write_file(dir / "p.csv", "threshold_state,mean_workable_period_h\n1,30\n");
  const Climate c = read_climate(dir.string());
  EXPECT_NEAR(c.require_chain().transition(0, 1), 0.06 / 0.6, 1e-14);
  EXPECT_NEAR(c.require_chain().transition(1, 0), 0.06 / 0.4, 1e-14);
  EXPECT_NEAR(threshold_characteristics(c.require_chain()).at(0).mean_workable_period_h.value(), 30.0, 1e-10);
}

TEST(ThresholdCharacteristics, NeverWorkableThresholdHasNoPeriodsRatherThanZero) {
  // State 1 is transient (left for good after the first step): threshold 1 is never workable in
  // the long run, so its workable and downtime periods do not exist; threshold 2 is crossed.
  MarkovChain chain;
  chain.time_step_h = 3.0;
  chain.transition = Eigen::MatrixXd(3, 3);
  chain.transition << 0.5, 0.5, 0.0,
                      0.0, 0.8, 0.2,
                      0.0, 0.4, 0.6;
  const auto t = threshold_characteristics(chain);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].workable_fraction, 0.0);
  EXPECT_FALSE(t[0].mean_workable_period_h.has_value());
  EXPECT_FALSE(t[0].mean_downtime_period_h.has_value());
  // Threshold 2: pi = (0, 2/3, 1/3), N = 2/3 * 0.2 per step; D_down = (1/3) / N * 3 h = 7.5 h.
  EXPECT_NEAR(t[1].mean_downtime_period_h.value(), 7.5, 1e-12);
  EXPECT_NEAR(t[1].mean_workable_period_h.value(), 15.0, 1e-12);
}

TEST(ClimateReader, NorthSeaStatePeriodsMatchTheNora3Hindcast) {
  // The representative Tz of the MARIN states 1-5 are the NORA3 (southern North Sea, 2000)
  // conditional means of Tm02 per 1 m Hs class; recompute them from the hindcast.
  const auto file = test::shared_data() / "metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv";
  WORKABILITY_REQUIRE_SHARED("metocean/NORA3_wind_wave_lon1.32_lat53.324_20000101_20001231.csv");
  const auto table = csv::read_file(file.string());
  const auto c_hs = table.column("hs"), c_tz = table.column("tm2");
  std::vector<double> sum(8, 0.0), count(8, 0.0);
  for (const auto& row : table.rows) {
    const double hs = table.number(row, c_hs);
    const auto k = static_cast<std::size_t>(std::min(7.0, std::floor(hs)));
    sum[k] += table.number(row, c_tz);
    count[k] += 1.0;
  }
  const Climate c = northsea();
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_TRUE(c.states[k].tz_s.has_value());
    EXPECT_NEAR(*c.states[k].tz_s, sum[k] / count[k], 0.006) << "state " << k + 1;
  }
}
