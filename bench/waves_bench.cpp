// Waves-stage performance on the path the workability stage takes: limiting-Hs
// statistics for one vessel, 8 headings x 18 Tz columns (the IACS Rec. 34 diagram) x 6 criteria,
// RAOs on 256 frequencies x 36 directions, cos^2 spreading, JONSWAP 3.3 at unit Hs.
//   BM_CheapPath     moment_weights once, unit-Hs spectra once per Tz, spread |H|^2 once per
//                    criterion and heading, then one response_moments + statistic per cell
//   BM_GeneralPath   directional_spectrum + response_spectrum + moments per cell (for contrast)
//   BM_ConfidenceBand  Ochi-Bolton 5 % / mode / 95 % of the largest of 3000
// Run: build/bench/bench_waves
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "waves/waves.hpp"

namespace {
using namespace workability::waves;

constexpr double deg = std::numbers::pi / 180.0;
constexpr int criteria = 6;
constexpr int headings = 8;

struct Case {
  std::vector<double> omega = frequency_grid();
  std::vector<double> directions;
  std::vector<double> tz_s;
  std::vector<Eigen::MatrixXd> rao_squared;  // per criterion, nw x nb
  Spreading spreading{SpreadingKind::cos_n, 2.0};
  StatisticSpec statistic{Statistic::mpm_duration, 1000.0, 3.0 * 3600.0};
};

Case make_case() {
  Case c;
  for (int j = 0; j < 36; ++j) c.directions.push_back(10.0 * j * deg);
  for (int t = 0; t < 18; ++t) c.tz_s.push_back(1.5 + t);
  const auto nw = static_cast<Eigen::Index>(c.omega.size());
  for (int k = 0; k < criteria; ++k) {
    Eigen::MatrixXd h2(nw, 36);
    for (Eigen::Index i = 0; i < nw; ++i)
      for (Eigen::Index j = 0; j < 36; ++j) {
        const double w = c.omega[static_cast<std::size_t>(i)];
        const double w0 = 0.4 + 0.1 * k;  // a resonance per criterion
        h2(i, j) = (1.0 + std::cos(c.directions[static_cast<std::size_t>(j)] * (k + 1))) /
                   (std::pow(1.0 - (w / w0) * (w / w0), 2) + 0.04 * (w / w0) * (w / w0));
      }
    c.rao_squared.push_back(h2);
  }
  return c;
}

Spectrum unit_spectrum(double tz) {
  SpectrumParameters p;
  p.period_s = tz;
  p.period_kind = PeriodKind::tz;
  return make_spectrum(p);
}

void BM_CheapPath(benchmark::State& state) {
  const Case c = make_case();
  double total = 0.0;
  for (auto _ : state) {
    const auto q = moment_weights(c.omega);
    std::vector<Eigen::VectorXd> spectra;
    for (double tz : c.tz_s) spectra.push_back(density(unit_spectrum(tz), c.omega));
    for (int h = 0; h < headings; ++h) {
      const auto w = direction_weights(c.spreading, 45.0 * h * deg, c.directions);
      for (const auto& h2 : c.rao_squared) {
        const Eigen::VectorXd g = spread_rao_squared(h2, w);
        for (const auto& s : spectra) total += statistic_value(c.statistic, response_moments(q, g, s));
      }
    }
    benchmark::DoNotOptimize(total);
  }
  state.counters["cells"] = headings * 18 * criteria;
}
BENCHMARK(BM_CheapPath)->Unit(benchmark::kMillisecond);

void BM_GeneralPath(benchmark::State& state) {
  const Case c = make_case();
  double total = 0.0;
  for (auto _ : state) {
    const auto q = moment_weights(c.omega);
    for (int h = 0; h < headings; ++h)
      for (double tz : c.tz_s) {
        const SeaState sea{{SeaComponent{unit_spectrum(tz), 45.0 * h * deg, c.spreading}}};
        const Eigen::MatrixXd s = directional_spectrum(sea, c.omega, c.directions);
        for (const auto& h2 : c.rao_squared)
          total += statistic_value(c.statistic, moments(q, response_spectrum(h2, s)));
      }
    benchmark::DoNotOptimize(total);
  }
  state.counters["cells"] = headings * 18 * criteria;
}
BENCHMARK(BM_GeneralPath)->Unit(benchmark::kMillisecond);

void BM_ConfidenceBand(benchmark::State& state) {
  const OrderStatistic s{Rayleigh{1.0}, 3000.0, 1};
  for (auto _ : state) benchmark::DoNotOptimize(confidence_band(s));
}
BENCHMARK(BM_ConfidenceBand)->Unit(benchmark::kMicrosecond);

}  // namespace
