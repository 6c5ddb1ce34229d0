#include "mooring/io/qtf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "hydro/hydro_db.hpp"

namespace workability::mooring {

namespace {
/// Index of a value in a sorted grid, matched to 1e-9 relative.
std::size_t index_of(const std::vector<double>& grid, double x) {
  const auto it = std::lower_bound(grid.begin(), grid.end(), x - 1e-9 * std::abs(x));
  return static_cast<std::size_t>(it - grid.begin());
}
}  // namespace

Qtf read_qtf(const std::string& path) {
  const csv::Table t = csv::read_file(path);
  const std::size_t ch = t.column("heading_deg"), c1 = t.column("omega_1_rad_s"), c2 = t.column("omega_2_rad_s"),
                    cd = t.column("dof"), cr = t.column("re"), ci = t.column("im");
  struct Entry {
    double heading, w1, w2;
    int dof;
    std::complex<double> q;
    std::size_t line;
  };
  std::vector<Entry> entries;
  std::set<double> omegas, headings;
  for (const auto& row : t.rows) {
    Entry e;
    e.line = row.line;
    e.heading = t.number(row, ch);
    e.w1 = t.number(row, c1);
    e.w2 = t.number(row, c2);
    const auto dof = hydro::parse_dof(t.text(row, cd));
    if (!dof)
      throw InputError(path, fmt::format("line {}, column dof", row.line),
                       fmt::format("unknown DOF '{}' (surge, sway, heave, roll, pitch, yaw)", t.text(row, cd)));
    e.dof = static_cast<int>(*dof);
    e.q = {t.number(row, cr), t.number(row, ci)};
    if (!(e.w1 > 0.0) || !(e.w2 > 0.0) || e.w1 > 100.0 || e.w2 > 100.0)
      throw InputError(path, fmt::format("line {}, column omega", row.line), "frequencies must lie in (0, 100] rad/s");
    if (e.heading < -360.0 || e.heading > 360.0)
      throw InputError(path, fmt::format("line {}, column heading_deg", row.line), "headings must lie in [-360, 360] deg");
    omegas.insert(e.w1);
    omegas.insert(e.w2);
    headings.insert(e.heading);
    entries.push_back(e);
  }
  if (entries.empty()) throw InputError(path, "", "no QTF rows");
  Qtf q;
  q.source = path;
  q.omega_rad_s.assign(omegas.begin(), omegas.end());
  std::vector<double> heading_deg(headings.begin(), headings.end());
  if (q.omega_rad_s.size() > max_qtf_frequencies)
    throw InputError(path, "column omega_1_rad_s", fmt::format("{} frequencies; at most {}", q.omega_rad_s.size(), max_qtf_frequencies));
  if (heading_deg.size() > max_qtf_headings)
    throw InputError(path, "column heading_deg", fmt::format("{} headings; at most {}", heading_deg.size(), max_qtf_headings));
  if (q.omega_rad_s.size() < 2) throw InputError(path, "column omega_1_rad_s", "a QTF needs two frequencies or more");
  for (double h : heading_deg) q.heading_rad.push_back(h * std::numbers::pi / 180.0);
  const std::size_t nw = q.omega_rad_s.size();
  q.values.resize(heading_deg.size());
  // Which (heading, dof, i, j) were given, to check the grid is complete and pairs agree.
  std::vector<std::array<std::vector<char>, 6>> given(heading_deg.size());
  for (const Entry& e : entries) {
    const std::size_t ib = index_of(heading_deg, e.heading), i = index_of(q.omega_rad_s, e.w1), j = index_of(q.omega_rad_s, e.w2);
    auto& m = q.values[ib][static_cast<std::size_t>(e.dof)];
    auto& g = given[ib][static_cast<std::size_t>(e.dof)];
    if (m.size() == 0) {
      m = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(nw), static_cast<Eigen::Index>(nw));
      g.assign(nw * nw, 0);
    }
    const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
    if (i == j && std::abs(e.q.imag()) > 1e-6 * std::max(1.0, std::abs(e.q.real())))
      throw InputError(path, fmt::format("line {}, column im", e.line), "a diagonal entry (omega_1 = omega_2) is the mean drift: it must be real");
    // The conjugate pair, where given, must agree: Q(w2, w1) = conj Q(w1, w2).
    if (g[j * nw + i] && std::abs(m(jj, ii) - std::conj(e.q)) > 1e-6 * std::max(1.0, std::abs(e.q)))
      throw InputError(path, fmt::format("line {}", e.line),
                       fmt::format("Q({:g}, {:g}) is not the conjugate of Q({:g}, {:g}) given before", e.w1, e.w2, e.w2, e.w1));
    if (g[i * nw + j]) throw InputError(path, fmt::format("line {}", e.line), fmt::format("the pair ({:g}, {:g}) is given twice", e.w1, e.w2));
    m(ii, jj) = e.q;
    m(jj, ii) = std::conj(e.q);
    g[i * nw + j] = 1;
  }
  for (std::size_t ib = 0; ib < heading_deg.size(); ++ib)
    for (int d = 0; d < 6; ++d) {
      const auto& g = given[ib][static_cast<std::size_t>(d)];
      if (g.empty()) continue;
      for (std::size_t i = 0; i < nw; ++i)
        for (std::size_t j = 0; j <= i; ++j)
          if (!g[i * nw + j] && !g[j * nw + i])
            throw InputError(path, "grid",
                             fmt::format("heading {:g} deg, {}: the pair ({:g}, {:g}) rad/s is missing (the grid must be complete)",
                                         heading_deg[ib], hydro::to_string(static_cast<hydro::Dof>(d)), q.omega_rad_s[i],
                                         q.omega_rad_s[j]));
    }
  return q;
}

}  // namespace workability::mooring
