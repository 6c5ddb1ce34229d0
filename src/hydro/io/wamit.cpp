#include "hydro/io/wamit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"

namespace workability::hydro {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

struct Line {
  std::size_t number = 0;  // 1-based
  std::string text;
  std::vector<std::string> tokens;
};

bool exists(const std::string& path) { return std::filesystem::is_regular_file(path); }

std::vector<Line> read_lines(const std::string& path) {
  std::istringstream in(read_text_file(path, "a WAMIT file"));
  std::vector<Line> lines;
  std::string text;
  std::size_t n = 0;
  while (std::getline(in, text)) {
    ++n;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    Line line{n, text, {}};
    std::istringstream tokens(text);
    std::string token;
    while (tokens >> token) line.tokens.push_back(token);
    lines.push_back(std::move(line));
  }
  return lines;
}

std::optional<double> parse_number(std::string token) {
  // Fortran writes double-precision exponents with D.
  for (char& c : token)
    if (c == 'D' || c == 'd') c = 'E';
  return csv::to_number(token);
}

std::string line_where(const Line& line) { return "line " + std::to_string(line.number); }

double number_at(const std::string& path, const Line& line, std::size_t k, const std::string& field) {
  if (k >= line.tokens.size())
    throw InputError(path, line_where(line),
                     fmt::format("{}: expected at least {} values on the line, found {}", field, k + 1, line.tokens.size()));
  const auto value = parse_number(line.tokens[k]);
  if (!value) throw InputError(path, line_where(line), fmt::format("{}: expected a number, got '{}'", field, line.tokens[k]));
  return *value;
}

int integer_at(const std::string& path, const Line& line, std::size_t k, const std::string& field) {
  const double value = number_at(path, line, k, field);
  if (value != std::round(value) || std::abs(value) > 1e9)
    throw InputError(path, line_where(line), fmt::format("{}: expected an integer, got '{}'", field, line.tokens[k]));
  return static_cast<int>(value);
}

/// A rigid-body mode index 1..6 -> 0..5.
int mode_at(const std::string& path, const Line& line, std::size_t k, const std::string& field) {
  const int mode = integer_at(path, line, k, field);
  if (mode < 1 || mode > 6)
    throw InputError(path, line_where(line),
                     fmt::format("{}: expected a rigid-body mode 1..6, got {} (generalised modes and several bodies "
                                 "are not supported)", field, mode));
  return mode - 1;
}

int rotational(int i) { return i >= 3 ? 1 : 0; }

double omega_from_column(const std::string& path, const Line& line, double value, bool is_period) {
  if (!(value > 0.0))
    throw InputError(path, line_where(line), fmt::format("PER: expected a period or frequency > 0, got {}", value));
  // A period below about 1e-308 s gives an infinite omega, which no tolerance matches: the
  // frequency axis would then lose the row.
  const double omega = is_period ? two_pi / value : value;
  if (!std::isfinite(omega))
    throw InputError(path, line_where(line), fmt::format("PER: period {} s gives no finite frequency", value));
  return omega;
}

/// BETA in degrees: finite and within one turn either way, so that its radians stay finite and
/// comparable.
double heading_at(const std::string& path, const Line& line, std::size_t k, const std::string& field) {
  const double beta_deg = number_at(path, line, k, field);
  if (std::abs(beta_deg) > 360.0)
    throw InputError(path, line_where(line), fmt::format("{}: expected a wave heading in [-360, 360] deg, got {}", field, beta_deg));
  return beta_deg;
}

/// Index of `value` in `axis` (relative tolerance 1e-6, WAMIT writes 7 digits), or npos.
std::size_t find_close(const std::vector<double>& axis, double value) {
  for (std::size_t k = 0; k < axis.size(); ++k)
    if (std::abs(axis[k] - value) <= 1e-6 * std::max(1.0, std::abs(value))) return k;
  return std::string::npos;
}

// Axes are bounded so that a hostile file cannot make the (quadratic) look-ups or the grid
// unbounded (docs/formats/limits.md).
constexpr std::size_t max_wamit_periods = 5000;
constexpr std::size_t max_wamit_headings = 3600;

void add_unique(std::vector<double>& axis, double value, std::size_t most, const std::string& path, const Line& line,
                const char* what) {
  if (find_close(axis, value) != std::string::npos) return;
  if (axis.size() == most)
    throw InputError(path, line_where(line), fmt::format("more than {} distinct {}: too large a database", most, what));
  axis.push_back(value);
}

std::string trim_copy(const std::string& s) { return std::string(csv::trim(s)); }

/// Data lines of a numeric WAMIT output file: every non-blank line.
std::vector<Line> data_lines(const std::string& path) {
  auto lines = read_lines(path);
  std::vector<Line> out;
  for (auto& line : lines)
    if (!line.tokens.empty()) out.push_back(std::move(line));
  if (out.empty()) throw InputError(path, "", "the file has no data lines");
  return out;
}

/// Reads "KEY=VALUE" lines of a .cfg.
std::optional<int> cfg_integer(const std::vector<Line>& lines, const std::string& path, const std::string& key) {
  for (const auto& line : lines) {
    const auto eq = line.text.find('=');
    if (eq == std::string::npos) continue;
    std::string name = trim_copy(line.text.substr(0, eq));
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    if (name != key) continue;
    const auto value = csv::to_number(csv::trim(line.text.substr(eq + 1)));
    if (!value || *value != std::round(*value))
      throw InputError(path, line_where(line), key + ": expected an integer value");
    return static_cast<int>(*value);
  }
  return std::nullopt;
}

/// Numbers following `label` on a line of the .out.
std::vector<double> numbers_after(const std::string& text, const std::string& label) {
  std::vector<double> values;
  const auto pos = text.find(label);
  if (pos == std::string::npos) return values;
  std::istringstream rest(text.substr(pos + label.size()));
  std::string token;
  while (rest >> token) {
    const auto v = parse_number(token);
    if (!v) break;
    values.push_back(*v);
  }
  return values;
}

}  // namespace

Matrix6 rigid_body_mass_matrix(double mass_kg, const Eigen::Vector3d& cg_m, const Eigen::Matrix3d& inertia) {
  Eigen::Matrix3d skew;  // [cg]x: skew * v = cg x v
  skew << 0.0, -cg_m.z(), cg_m.y(), cg_m.z(), 0.0, -cg_m.x(), -cg_m.y(), cg_m.x(), 0.0;
  Matrix6 m = Matrix6::Zero();
  m.topLeftCorner<3, 3>() = mass_kg * Eigen::Matrix3d::Identity();
  // Force from a rotation theta: m (theta x cg) = -m [cg]x theta; moment from a translation: m cg x a.
  m.topRightCorner<3, 3>() = -mass_kg * skew;
  m.bottomLeftCorner<3, 3>() = mass_kg * skew;
  m.bottomRightCorner<3, 3>() = inertia;
  return m;
}

WamitConstants read_wamit_constants(const std::string& prefix, const WamitReadOptions& options) {
  WamitConstants c;
  std::vector<std::string> notes;
  std::optional<double> rho_out, g_out, ulen_out, g_gdf, ulen_gdf;

  const std::string cfg = prefix + ".cfg";
  if (exists(cfg)) {
    const auto lines = read_lines(cfg);
    c.altfrc = cfg_integer(lines, cfg, "IALTFRC").value_or(0);
    c.altpot = cfg_integer(lines, cfg, "IALTPOT").value_or(0);
    auto per = cfg_integer(lines, cfg, "IPEROUT");
    if (!per) per = cfg_integer(lines, cfg, "IPERIO");
    if (per) {
      if (*per != 1 && *per != 2)
        throw InputError(cfg, "field IPEROUT/IPERIO",
                         fmt::format("value {} (wavenumber columns) is not supported; expected 1 (period) or 2 (omega)", *per));
      c.input_is_period = *per == 1;
    }
  }
  const std::string gdf = prefix + ".gdf";
  if (exists(gdf)) {
    const auto lines = read_lines(gdf);
    if (lines.size() >= 2 && lines[1].tokens.size() >= 2) {
      ulen_gdf = number_at(gdf, lines[1], 0, "ULEN");
      g_gdf = number_at(gdf, lines[1], 1, "GRAV");
    }
  }
  const std::string out = prefix + ".out";
  if (exists(out)) {
    std::istringstream in(read_text_file(out, "a WAMIT .out file"));
    std::string text;
    while (std::getline(in, text)) {
      if (auto v = numbers_after(text, "Gravity:"); !v.empty()) g_out = v[0];
      if (auto v = numbers_after(text, "Length scale:"); !v.empty()) ulen_out = v[0];
      if (auto v = numbers_after(text, "Water density:"); !v.empty()) rho_out = v[0];
      if (auto v = numbers_after(text, "Volumes (VOLX,VOLY,VOLZ):"); v.size() >= 3) c.volume_m3 = (v[0] + v[1] + v[2]) / 3.0;
      if (auto v = numbers_after(text, "Center of Buoyancy (Xb,Yb,Zb):"); v.size() >= 3) c.cb_out_m = Eigen::Vector3d(v[0], v[1], v[2]);
      if (auto v = numbers_after(text, "Center of Gravity  (Xg,Yg,Zg):"); !v.empty())
        c.cg_out_m = v.size() >= 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : Eigen::Vector3d(0.0, 0.0, v.back());
      if (text.find("Output from  WAMIT") != std::string::npos && g_out) break;  // constants come first
    }
  }
  if (options.g_m_s2) {
    c.g_m_s2 = *options.g_m_s2;
    notes.emplace_back("g given by the caller");
  } else if (g_out) {
    c.g_m_s2 = *g_out;
    notes.emplace_back("g from " + out);
  } else if (g_gdf) {
    c.g_m_s2 = *g_gdf;
    notes.emplace_back("g from " + gdf);
  } else {
    notes.emplace_back("g: default 9.80665 m/s^2 (no .out or .gdf)");
  }
  if (options.ulen_m) {
    c.ulen_m = *options.ulen_m;
    notes.emplace_back("ULEN given by the caller");
  } else if (ulen_out) {
    c.ulen_m = *ulen_out;
    notes.emplace_back("ULEN from " + out);
  } else if (ulen_gdf) {
    c.ulen_m = *ulen_gdf;
    notes.emplace_back("ULEN from " + gdf);
  } else {
    notes.emplace_back("ULEN: default 1 m (no .out or .gdf)");
  }
  if (options.rho_kg_m3) {
    c.rho_kg_m3 = *options.rho_kg_m3;
    notes.emplace_back("rho given by the caller");
  } else if (rho_out) {
    c.rho_kg_m3 = *rho_out;
    notes.emplace_back("rho from " + out);
  } else {
    notes.emplace_back("rho: 1025 kg/m^3 unless the .frc (form 2) gives it");
  }
  if (!(c.g_m_s2 > 0.0) || !(c.ulen_m > 0.0) || !(c.rho_kg_m3 > 0.0))
    throw InputError(prefix, "", fmt::format("constants must be > 0: g = {}, ULEN = {}, rho = {}", c.g_m_s2, c.ulen_m, c.rho_kg_m3));

  const std::string pot = prefix + ".pot";
  if (exists(pot)) {
    const auto lines = read_lines(pot);
    // Two layouts. Alternative form 1 (IALTPOT=1, WAMIT V6): header, ISOR, IRR,
    // "HBOT XBODY YBODY ZBODY PHIBODY", ... Standard form: header, HBOT, "IRAD IDIFF", ...
    if (lines.size() < 4) throw InputError(pot, "", "expected at least 4 lines (header, HBOT, ...)");
    const bool old_form = c.altpot == 1 || (c.altpot == 0 && lines[2].tokens.size() == 1);
    const Line& hbot_line = old_form ? lines[3] : lines[1];
    const double hbot = number_at(pot, hbot_line, 0, "HBOT");
    if (hbot == 0.0) throw InputError(pot, line_where(hbot_line), "HBOT: water depth 0; expected > 0, or < 0 for infinite depth");
    c.depth_m = hbot < 0.0 ? std::numeric_limits<double>::infinity() : hbot;
    notes.emplace_back(std::string("depth from ") + pot + (hbot < 0.0 ? " (HBOT < 0: infinite)" : ""));
  } else {
    notes.emplace_back("depth: infinite (no .pot)");
  }
  for (std::size_t k = 0; k < notes.size(); ++k) c.notes += (k ? "; " : "") + notes[k];
  return c;
}

WamitComplexTable read_wamit_complex_table(const std::string& path, bool input_is_period) {
  const auto lines = data_lines(path);
  WamitComplexTable t;
  struct Entry {
    double omega, heading;
    int mode;
    std::complex<double> value;
    double mod, pha_deg;
    const Line* line;
  };
  std::vector<Entry> entries;
  entries.reserve(lines.size());
  for (const auto& line : lines) {
    if (line.tokens.size() < 7)
      throw InputError(path, line_where(line),
                       fmt::format("expected 7 values 'PER BETA I Mod Pha Re Im', found {}", line.tokens.size()));
    const double per = number_at(path, line, 0, "PER");
    const double omega = omega_from_column(path, line, per, input_is_period);
    const double beta_deg = heading_at(path, line, 1, "BETA");
    const int mode = mode_at(path, line, 2, "I");
    const double mod = number_at(path, line, 3, "Mod");
    const double pha = number_at(path, line, 4, "Pha");
    const std::complex<double> x(number_at(path, line, 5, "Re"), number_at(path, line, 6, "Im"));
    if (mod < 0.0) throw InputError(path, line_where(line), fmt::format("Mod: expected >= 0, got {}", mod));
    entries.push_back({omega, beta_deg * std::numbers::pi / 180.0, mode, x, mod, pha, &line});
    add_unique(t.omega_rad_s, omega, max_wamit_periods, path, line, "periods");
    add_unique(t.heading_rad, beta_deg * std::numbers::pi / 180.0, max_wamit_headings, path, line, "headings");
  }
  // The file's polar and Cartesian forms must agree: this pins Pha = arg(Re + i Im) in degrees.
  // WAMIT rounds the phase of negligible entries (|X| ~ 1e-12 of the peak), so only entries
  // above 1e-6 of their mode's peak are checked.
  double peak[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& e : entries) peak[e.mode] = std::max(peak[e.mode], e.mod);
  for (const auto& e : entries) {
    if (e.mod <= 1e-6 * peak[e.mode]) continue;
    const std::complex<double> polar = std::polar(e.mod, e.pha_deg * std::numbers::pi / 180.0);
    if (std::abs(polar - e.value) > 2e-4 * e.mod)
      throw InputError(path, line_where(*e.line),
                       fmt::format("Mod/Pha ({}, {} deg) disagree with Re/Im ({}, {})", e.mod, e.pha_deg, e.value.real(),
                                   e.value.imag()));
  }
  // Every (PER, BETA) pair of a run has its rows, so a table cannot have more pairs than rows;
  // refusing that here keeps a file of scattered periods and headings from allocating a grid
  // of their product (thousands of rows would ask for gigabytes).
  if (t.omega_rad_s.size() * t.heading_rad.size() > entries.size())
    throw InputError(path, "", fmt::format("{} periods x {} headings need at least {} rows, the file has {}: not a complete "
                                           "WAMIT table", t.omega_rad_s.size(), t.heading_rad.size(),
                                           t.omega_rad_s.size() * t.heading_rad.size(), entries.size()));
  std::sort(t.omega_rad_s.begin(), t.omega_rad_s.end());
  std::sort(t.heading_rad.begin(), t.heading_rad.end());
  const std::size_t nb = t.heading_rad.size();
  t.values.assign(t.omega_rad_s.size() * nb, ComplexVector6::Zero());
  std::vector<unsigned char> seen(t.values.size() * 6, 0);
  for (const auto& e : entries) {
    const std::size_t iw = find_close(t.omega_rad_s, e.omega);
    const std::size_t ib = find_close(t.heading_rad, e.heading);
    const std::size_t k = (iw * nb + ib) * 6 + static_cast<std::size_t>(e.mode);
    if (seen[k]) throw InputError(path, line_where(*e.line), "the same (PER, BETA, I) appears twice");
    seen[k] = 1;
    t.values[iw * nb + ib](e.mode) = e.value;
  }
  // The grid must be complete: every mode the file gives anywhere at every (PER, BETA), so that
  // a missing row can never read as a zero force (docs/formats/hydrodynamics.md).
  std::array<bool, 6> mode_present{};
  for (const auto& e : entries) mode_present[static_cast<std::size_t>(e.mode)] = true;
  for (std::size_t iw = 0; iw < t.omega_rad_s.size(); ++iw)
    for (std::size_t ib = 0; ib < nb; ++ib)
      for (std::size_t i = 0; i < 6; ++i)
        if (mode_present[i] && !seen[(iw * nb + ib) * 6 + i])
          throw InputError(path, "",
                           fmt::format("incomplete grid: no row for mode {} at {} = {:.6g}, BETA = {:g} deg (the file has "
                                       "that mode at other periods or headings)",
                                       i + 1, input_is_period ? "PER" : "omega",
                                       input_is_period ? two_pi / t.omega_rad_s[iw] : t.omega_rad_s[iw],
                                       t.heading_rad[ib] * 180.0 / std::numbers::pi));
  return t;
}

WamitForceControl read_wamit_frc(const std::string& path, int form, double rho_kg_m3, std::optional<double> volume_m3,
                                 std::optional<Eigen::Vector3d> centre_of_buoyancy_m) {
  const auto all = read_lines(path);
  // The header is the first line whatever it holds; after it, blank lines are skipped.
  std::vector<const Line*> lines;
  for (std::size_t k = 1; k < all.size(); ++k)
    if (!all[k].tokens.empty()) lines.push_back(&all[k]);
  std::size_t at = 0;
  auto next = [&](const char* what) -> const Line& {
    if (at >= lines.size()) throw InputError(path, "end of file", std::string("expected ") + what);
    return *lines[at++];
  };
  if (form == 0) {
    // Form 2: IOPTN, RHO, "XCG YCG ZCG", IMASS... ; form 1: IOPTN, VCG, three rows of XPRDCT.
    if (lines.size() < 4) throw InputError(path, "", "too short for a force control file");
    form = lines[3]->tokens.size() == 1 ? 2 : 1;
  }
  if (form != 1 && form != 2) throw InputError(path, "", fmt::format("IALTFRC = {} is not supported; expected 1 or 2", form));
  WamitForceControl frc;
  frc.form = form;
  (void)next("IOPTN (9 integers)");
  auto read_matrix6 = [&](const char* name) {
    Matrix6 m;
    for (int r = 0; r < 6; ++r) {
      const Line& row = next(name);
      if (row.tokens.size() != 6)
        throw InputError(path, line_where(row), fmt::format("{} row {}: expected 6 values, found {}", name, r + 1, row.tokens.size()));
      for (int col = 0; col < 6; ++col) m(r, col) = number_at(path, row, static_cast<std::size_t>(col), name);
    }
    return m;
  };
  auto flag = [&](const char* name) {
    const Line& l = next(name);
    const int v = integer_at(path, l, 0, name);
    if (v != 0 && v != 1) throw InputError(path, line_where(l), fmt::format("{}: expected 0 or 1, got {}", name, v));
    return v == 1;
  };
  if (form == 2) {
    const Line& rho_line = next("RHO");
    frc.rho_kg_m3 = number_at(path, rho_line, 0, "RHO");
    if (!(frc.rho_kg_m3 > 0.0)) throw InputError(path, line_where(rho_line), "RHO: expected a density > 0");
    const Line& cg = next("XCG YCG ZCG");
    frc.cg_m = Eigen::Vector3d(number_at(path, cg, 0, "XCG"), number_at(path, cg, 1, "YCG"), number_at(path, cg, 2, "ZCG"));
    if (flag("IMASS")) {
      frc.mass = read_matrix6("mass matrix");
      frc.has_mass = true;
    }
    if (flag("IDAMP")) frc.external_damping = read_matrix6("external damping matrix");
    if (flag("ISTIF")) frc.external_stiffness = read_matrix6("external stiffness matrix");
    return frc;
  }
  // Form 1: the body is freely floating with the mass of the displaced water, m = rho V, its
  // centre of gravity on the vertical through the centre of buoyancy at z = VCG, inertia from
  // the radii of gyration XPRDCT(i, j) about the body axes through the origin:
  // I_ij = m XPRDCT(i, j) |XPRDCT(i, j)|.
  const Line& vcg_line = next("VCG");
  const double vcg = number_at(path, vcg_line, 0, "VCG");
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    const Line& row = next("XPRDCT");
    if (row.tokens.size() != 3)
      throw InputError(path, line_where(row), fmt::format("XPRDCT row {}: expected 3 values, found {}", i + 1, row.tokens.size()));
    for (int j = 0; j < 3; ++j) r(i, j) = number_at(path, row, static_cast<std::size_t>(j), "XPRDCT");
  }
  if (!volume_m3)
    throw InputError(path, "field VCG", "alternative form 1 takes the mass from the displaced volume, but the .out with "
                                        "'Volumes (VOLX,VOLY,VOLZ)' was not found beside it");
  frc.rho_kg_m3 = rho_kg_m3;
  if (!centre_of_buoyancy_m)
    throw InputError(path, "field VCG", "alternative form 1 puts the centre of gravity above the centre of buoyancy, but the "
                                        ".out with 'Center of Buoyancy (Xb,Yb,Zb)' was not found beside it");
  frc.cg_m = Eigen::Vector3d(centre_of_buoyancy_m->x(), centre_of_buoyancy_m->y(), vcg);
  frc.radii_of_gyration_m = r;
  const double m = rho_kg_m3 * *volume_m3;
  const Eigen::Matrix3d inertia = m * r.cwiseProduct(r.cwiseAbs());
  frc.mass = rigid_body_mass_matrix(m, frc.cg_m, inertia);
  frc.has_mass = true;
  return frc;
}

std::vector<Vector6> read_wamit_mean_drift(const std::string& path, const std::vector<double>& omega_rad_s,
                                           const std::vector<double>& heading_rad, double rho, double g, double ulen,
                                           bool input_is_period) {
  const std::size_t nw = omega_rad_s.size(), nb = heading_rad.size();
  std::vector<Vector6> drift(nw * nb, Vector6::Zero());
  std::vector<unsigned char> seen(nw * nb * 6, 0);
  for (const auto& line : data_lines(path)) {
    if (line.tokens.size() < 8)
      throw InputError(path, line_where(line),
                       fmt::format("expected 8 values 'PER BETA1 BETA2 I Mod Pha Re Im', found {}", line.tokens.size()));
    const double per = number_at(path, line, 0, "PER");
    const double omega = omega_from_column(path, line, per, input_is_period);
    const double b1 = heading_at(path, line, 1, "BETA1"), b2 = heading_at(path, line, 2, "BETA2");
    // I = -4, -5, -6: WAMIT's second set of drift moments (the same moments by its other
    // definition, equal here to 1e-4); the positive modes are kept.
    if (const int i = integer_at(path, line, 3, "I"); i >= -6 && i <= -4) continue;
    const int mode = mode_at(path, line, 3, "I");
    const double re = number_at(path, line, 6, "Re");
    if (std::abs(b1 - b2) > 1e-9) continue;  // bidirectional pairs: not stored
    const std::size_t iw = find_close(omega_rad_s, omega);
    const std::size_t ib = find_close(heading_rad, b1 * std::numbers::pi / 180.0);
    if (iw == std::string::npos || ib == std::string::npos) continue;  // a period or heading the database does not have
    const std::size_t k = (iw * nb + ib) * 6 + static_cast<std::size_t>(mode);
    if (seen[k]) throw InputError(path, line_where(line), "the same (PER, BETA, I) appears twice");
    seen[k] = 1;
    drift[iw * nb + ib](mode) = re * rho * g * std::pow(ulen, 1 + rotational(mode));
  }
  for (std::size_t iw = 0; iw < nw; ++iw)
    for (std::size_t ib = 0; ib < nb; ++ib)
      for (int i = 0; i < 6; ++i)
        if (!seen[(iw * nb + ib) * 6 + static_cast<std::size_t>(i)])
          throw InputError(path, "", fmt::format("no mean drift for mode {} at T = {:.4g} s, beta = {:g} deg (the .3 file has it)",
                                                 i + 1, two_pi / omega_rad_s[iw], heading_rad[ib] * 180.0 / std::numbers::pi));
  return drift;
}

HydroDB read_wamit(const std::string& prefix, const WamitReadOptions& options) {
  const WamitConstants c = read_wamit_constants(prefix, options);
  HydroDB db;
  db.g_m_s2 = c.g_m_s2;
  db.depth_m = c.depth_m;
  double rho = c.rho_kg_m3;

  // .frc first: form 2 carries the density that dimensionalises everything else.
  WamitForceControl frc;
  if (options.read_frc) {
    frc = read_wamit_frc(prefix + ".frc", c.altfrc, c.rho_kg_m3, c.volume_m3, c.cb_out_m);
    if (frc.form == 2 && !options.rho_kg_m3) rho = frc.rho_kg_m3;
    db.mass = frc.mass;
    db.external_damping = frc.external_damping;
    db.external_stiffness = frc.external_stiffness;
    db.centre_of_gravity_m = frc.cg_m;
  } else if (c.cg_out_m) {
    db.centre_of_gravity_m = *c.cg_out_m;
  }
  db.rho_kg_m3 = rho;
  if (c.volume_m3) db.displaced_volume_m3 = *c.volume_m3;
  const double L = c.ulen_m;
  const double g = c.g_m_s2;

  // .1: PER I J Abar [Bbar]
  const std::string path1 = prefix + ".1";
  const auto lines1 = data_lines(path1);
  std::vector<double> omegas;
  for (const auto& line : lines1) {
    const double per = number_at(path1, line, 0, "PER");
    if (per > 0.0)
      add_unique(omegas, omega_from_column(path1, line, per, c.input_is_period), max_wamit_periods, path1, line, "periods");
  }
  std::sort(omegas.begin(), omegas.end());
  if (omegas.empty()) throw InputError(path1, "", "no row with PER > 0 (only zero/infinite-frequency limits)");
  const std::size_t nw = omegas.size();
  db.omega_rad_s = omegas;
  db.added_mass.assign(nw, Matrix6::Zero());
  db.radiation_damping.assign(nw, Matrix6::Zero());
  // Which (I, J) pairs each period has: every period must have every pair the file gives.
  std::vector<std::array<bool, 36>> pairs_seen(nw);
  std::array<bool, 36> pairs_present{};
  for (const auto& line : lines1) {
    const double per = number_at(path1, line, 0, "PER");
    const int i = mode_at(path1, line, 1, "I");
    const int j = mode_at(path1, line, 2, "J");
    const double scale = rho * std::pow(L, 3 + rotational(i) + rotational(j));
    const double a = number_at(path1, line, 3, "A(I,J)") * scale;
    if (per < 0.0) {  // PER = -1: zero frequency (infinite period)
      if (!db.added_mass_zero) db.added_mass_zero = Matrix6::Zero();
      (*db.added_mass_zero)(i, j) = a;
    } else if (per == 0.0) {  // PER = 0: infinite frequency (zero period)
      if (!db.added_mass_infinite) db.added_mass_infinite = Matrix6::Zero();
      (*db.added_mass_infinite)(i, j) = a;
    } else {
      const double omega = omega_from_column(path1, line, per, c.input_is_period);
      const std::size_t iw = find_close(omegas, omega);
      const auto pair = static_cast<std::size_t>(6 * i + j);
      if (pairs_seen[iw][pair]) throw InputError(path1, line_where(line), "the same (PER, I, J) appears twice");
      pairs_seen[iw][pair] = pairs_present[pair] = true;
      db.added_mass[iw](i, j) = a;
      db.radiation_damping[iw](i, j) = number_at(path1, line, 4, "B(I,J)") * scale * omega;
    }
  }

  for (std::size_t iw = 0; iw < nw; ++iw)
    for (std::size_t pair = 0; pair < 36; ++pair)
      if (pairs_present[pair] && !pairs_seen[iw][pair])
        throw InputError(path1, "",
                         fmt::format("incomplete grid: no row for I = {}, J = {} at omega = {:.6g} rad/s (the file has "
                                     "that pair at other periods)",
                                     pair / 6 + 1, pair % 6 + 1, omegas[iw]));

  // .3: excitation per unit amplitude
  const std::string path3 = prefix + ".3";
  const WamitComplexTable t3 = read_wamit_complex_table(path3, c.input_is_period);
  if (t3.omega_rad_s.size() != nw)
    throw InputError(path3, "", fmt::format("{} periods, but {} has {}; both must come from the same run", t3.omega_rad_s.size(), path1, nw));
  for (std::size_t iw = 0; iw < nw; ++iw)
    if (find_close(omegas, t3.omega_rad_s[iw]) != iw)
      throw InputError(path3, "", fmt::format("period {} s is not among the periods of {}", two_pi / t3.omega_rad_s[iw], path1));
  db.heading_rad = t3.heading_rad;
  db.excitation = t3.values;
  for (auto& f : db.excitation)
    for (int i = 0; i < 6; ++i) f(i) *= rho * g * std::pow(L, 2 + rotational(i));

  // .hst: I J Cbar
  const std::string pathh = prefix + ".hst";
  for (const auto& line : data_lines(pathh)) {
    const int i = mode_at(pathh, line, 0, "I");
    const int j = mode_at(pathh, line, 1, "J");
    db.hydrostatic_stiffness(i, j) = number_at(pathh, line, 2, "C(I,J)") * rho * g * std::pow(L, 2 + rotational(i) + rotational(j));
  }

  // .9: mean drift by pressure integration, when the run wrote it.
  const std::string path9 = prefix + ".9";
  const bool drift = exists(path9);
  if (drift) db.mean_drift = read_wamit_mean_drift(path9, db.omega_rad_s, db.heading_rad, rho, g, L, c.input_is_period);

  db.provenance.source = prefix;
  db.provenance.origin = DatabaseOrigin::wamit;
  db.provenance.notes = fmt::format(
      "WAMIT non-dimensional .1 .3 .hst scaled with rho = {} kg/m^3, g = {} m/s^2, ULEN = {} m; {}; .frc form {}{}", rho, g, L,
      c.notes, options.read_frc ? std::to_string(frc.form) : std::string("not read"),
      frc.form == 1 && options.read_frc ? " (mass = rho x mean(VOLX, VOLY, VOLZ) from .out, CG above the centre of buoyancy)" : "");
  db.provenance.notes += drift ? "; mean drift from .9 (pressure integration)" : "; no .9: no mean drift";
  return db;
}

std::vector<std::pair<std::string, std::string>> format_wamit(const HydroDB& db, const WamitWriteOptions& options) {
  const double L = options.ulen_m;
  const double rho = db.rho_kg_m3;
  const double g = db.g_m_s2;
  const std::size_t nw = db.frequency_count();
  const std::size_t nb = db.heading_count();
  if (!(L > 0.0)) throw InputError("WamitWriteOptions", "field ulen_m", "expected > 0");
  if (db.added_mass.size() != nw || db.radiation_damping.size() != nw || db.excitation.size() != nw * nb)
    throw InputError(db.provenance.source, "HydroDB", "array sizes do not match the frequency and heading axes");
  for (double w : db.omega_rad_s)
    if (!(w > 0.0)) throw InputError(db.provenance.source, "field omega_rad_s", fmt::format("WAMIT needs periods: omega {} is not > 0", w));
  auto period = [](double w) { return two_pi / w; };
  auto scale_a = [&](int i, int j) { return rho * std::pow(L, 3 + rotational(i) + rotational(j)); };
  std::vector<std::pair<std::string, std::string>> files;

  // Ascending period (descending omega), as in the reference runs.
  std::string s1;
  auto write_limit = [&](double per, const Matrix6& a) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) s1 += fmt::format("{:17.9E} {:5d} {:5d} {:17.9E}\n", per, i + 1, j + 1, a(i, j) / scale_a(i, j));
  };
  if (db.added_mass_zero) write_limit(-1.0, *db.added_mass_zero);
  if (db.added_mass_infinite) write_limit(0.0, *db.added_mass_infinite);
  for (std::size_t k = nw; k-- > 0;) {
    const double w = db.omega_rad_s[k];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        s1 += fmt::format("{:17.9E} {:5d} {:5d} {:17.9E} {:17.9E}\n", period(w), i + 1, j + 1, db.added_mass[k](i, j) / scale_a(i, j),
                          db.radiation_damping[k](i, j) / (scale_a(i, j) * w));
  }
  files.emplace_back("1", std::move(s1));

  std::string s3;
  for (std::size_t k = nw; k-- > 0;)
    for (std::size_t ib = 0; ib < nb; ++ib)
      for (int i = 0; i < 6; ++i) {
        const std::complex<double> x = db.excitation_at(k, ib)(i) / (rho * g * std::pow(L, 2 + rotational(i)));
        s3 += fmt::format("{:17.9E} {:17.9E} {:5d} {:17.9E} {:17.9E} {:17.9E} {:17.9E}\n", period(db.omega_rad_s[k]),
                          db.heading_rad[ib] * 180.0 / std::numbers::pi, i + 1, std::abs(x), std::arg(x) * 180.0 / std::numbers::pi,
                          x.real(), x.imag());
      }
  files.emplace_back("3", std::move(s3));

  std::string sh;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      sh += fmt::format("{:6d} {:5d} {:17.9E}\n", i + 1, j + 1,
                        db.hydrostatic_stiffness(i, j) / (rho * g * std::pow(L, 2 + rotational(i) + rotational(j))));
  files.emplace_back("hst", std::move(sh));

  if (options.write_frc) {
    std::string f = "Written by workability from " + db.provenance.source + " (IALTFRC=2)\n1 0 1 1 0 0 0 0 0\n";
    f += fmt::format("{:.10g}\n{:.10g} {:.10g} {:.10g}\n", rho, db.centre_of_gravity_m.x(), db.centre_of_gravity_m.y(),
                     db.centre_of_gravity_m.z());
    auto matrix = [&](const Matrix6& m) {
      f += "1\n";
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) f += fmt::format("{:.12g}{}", m(i, j), j == 5 ? "\n" : " ");
    };
    matrix(db.mass);
    matrix(db.external_damping);
    matrix(db.external_stiffness);
    f += "0\n0\n";
    files.emplace_back("frc", std::move(f));
  }
  if (options.write_pot) {
    std::string p = "Written by workability from " + db.provenance.source + " (standard form)\n";
    p += std::isfinite(db.depth_m) ? fmt::format("{:.10g}\n", db.depth_m) : std::string("-1\n");
    p += "1 1\n" + std::to_string(nw) + "\n";
    for (std::size_t k = nw; k-- > 0;) p += fmt::format("{:.10g}{}", period(db.omega_rad_s[k]), k ? " " : "\n");
    p += std::to_string(nb) + "\n";
    for (std::size_t ib = 0; ib < nb; ++ib) p += fmt::format("{:.10g}{}", db.heading_rad[ib] * 180.0 / std::numbers::pi, ib + 1 < nb ? " " : "\n");
    p += "1\nbody.gdf\n0 0 0 0\n1 1 1 1 1 1\n";
    files.emplace_back("pot", std::move(p));
  }
  return files;
}

std::vector<std::string> write_wamit(const HydroDB& db, const std::string& prefix, const WamitWriteOptions& options) {
  std::vector<std::string> paths;
  for (const auto& [ext, text] : format_wamit(db, options)) {
    const std::string path = prefix + "." + ext;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw InputError(path, "", "cannot write the file");
    paths.push_back(path);
  }
  return paths;
}

}  // namespace workability::hydro
