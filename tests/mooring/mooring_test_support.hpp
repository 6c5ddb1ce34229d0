// What the mooring tests share: the database's coefficients between its frequencies, the zero
// up-crossings of a simulated record, the frequency domain's response variance on a set of
// wave components (the reference the time domain is held to), the tanker's four taut lines and
// a Pierson-Moskowitz sea.
#pragma once

#include <algorithm>
#include <complex>
#include <vector>

#include "hydro/hydro_db.hpp"
#include "mooring/cummins.hpp"
#include "mooring/io/berth_reader.hpp"
#include "waves/spectrum.hpp"

namespace workability::mooring::test {

/// The WAMIT tanker held by two lines ahead and two astern, each 100 m long from fairleads at
/// x = +-120 m, y = +-10 m to bollards at x = +-222 m, EA 6.2e7 N, 2 % pretension: surge
/// stiffness about 4 EA / L0 = 2.5e6 N/m, a surge period of about 40 s. Per side, the line ahead
/// first.
inline std::vector<MooringLine> four_taut_lines(double breaking_load_n) {
  std::vector<MooringLine> v;
  for (double side : {-1.0, 1.0})
    for (double end : {1.0, -1.0}) {
      MooringLine l;
      l.name = "l";
      l.fairlead_body_m = {120.0 * end, 10.0 * side, 0.0};
      l.bollard_earth_m = {222.0 * end, 10.0 * side, 0.0};
      l.unstretched_length_m = 100.0;
      l.axial_stiffness_n = 6.2e7;
      l.breaking_load_n = breaking_load_n;
      v.push_back(l);
    }
  return v;
}

/// The same lines as a berth in 30 m of water.
inline Berth four_line_berth(double breaking_load_n) {
  Berth b;
  b.name = "four lines";
  b.water_depth_m = 30.0;
  b.lines = four_taut_lines(breaking_load_n);
  return b;
}

/// A Pierson-Moskowitz spectrum of significant height hs [m] and peak period tp [s].
inline waves::Spectrum pierson_moskowitz(double hs_m, double tp_s) {
  waves::SpectrumParameters p;
  p.shape = waves::SpectrumShape::pierson_moskowitz;
  p.hs_m = hs_m;
  p.period_s = tp_s;
  p.period_kind = waves::PeriodKind::tp;
  return waves::make_spectrum(p);
}

/// A(w) or B(w) linear between the database's frequencies, held at the ends.
inline hydro::Matrix6 interpolate(const hydro::HydroDB& db, const std::vector<hydro::Matrix6>& m, double w) {
  const auto& om = db.omega_rad_s;
  std::size_t k = 1;
  while (k + 1 < om.size() && om[k] < w) ++k;
  const double t = std::clamp((w - om[k - 1]) / (om[k] - om[k - 1]), 0.0, 1.0);
  return (1.0 - t) * m[k - 1] + t * m[k];
}

/// Times [s] at which DOF `dof` crosses zero upwards, linear between output steps.
inline std::vector<double> zero_upcrossings(const CumminsResult& res, int dof) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < res.time_s.size(); ++i) {
    const double a = res.displacement[i - 1](dof), b = res.displacement[i](dof);
    if (a < 0.0 && b >= 0.0) crossings.push_back(res.time_s[i - 1] + (res.time_s[i] - res.time_s[i - 1]) * (-a) / (b - a));
  }
  return crossings;
}

/// The frequency domain's variance of each DOF on the components, sum |xi_c|^2 a_c^2 / 2, with
/// xi_c from [-w^2 (M + A(w)) + i w (B(w) + damping) + C + stiffness] xi = F_c.
inline hydro::Vector6 first_order_variance(const hydro::HydroDB& db, const WaveComponents& comps,
                                           const hydro::Matrix6& stiffness, const hydro::Matrix6& damping) {
  hydro::Vector6 variance = hydro::Vector6::Zero();
  for (std::size_t c = 0; c < comps.omega_rad_s.size(); ++c) {
    const double w = comps.omega_rad_s[c];
    const hydro::ComplexMatrix6 z =
        (-w * w * (db.mass + interpolate(db, db.added_mass, w)) + db.hydrostatic_stiffness + stiffness)
            .cast<std::complex<double>>() +
        std::complex<double>(0.0, w) * (interpolate(db, db.radiation_damping, w) + damping).cast<std::complex<double>>();
    const hydro::ComplexVector6 xi = z.partialPivLu().solve(comps.force_per_amplitude[c]);
    for (int d = 0; d < 6; ++d) variance(d) += 0.5 * std::norm(xi(d)) * comps.amplitude_m[c] * comps.amplitude_m[c];
  }
  return variance;
}

/// The variance of each DOF over the record from `from_s` on (mean removed).
inline hydro::Vector6 record_variance(const CumminsResult& res, double from_s) {
  hydro::Vector6 mean = hydro::Vector6::Zero(), sq = hydro::Vector6::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < res.time_s.size(); ++i) {
    if (res.time_s[i] < from_s) continue;
    mean += res.displacement[i];
    sq += res.displacement[i].cwiseProduct(res.displacement[i]);
    ++count;
  }
  mean /= static_cast<double>(count);
  return sq / static_cast<double>(count) - mean.cwiseProduct(mean);
}

}  // namespace workability::mooring::test
