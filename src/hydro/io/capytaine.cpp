#include "hydro/io/capytaine.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>
#include <netcdf.h>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace workability::hydro {
namespace {

/// A netCDF file opened read-only, closed on scope exit.
class NcFile {
 public:
  explicit NcFile(const std::string& path) : path_(path) {
    require_input_file(path, "a Capytaine netCDF file");
    const int status = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (status != NC_NOERR) throw InputError(path, "", std::string("cannot open as netCDF: ") + nc_strerror(status));
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  [[nodiscard]] bool has(const std::string& name) const {
    int var = 0;
    return nc_inq_varid(id_, name.c_str(), &var) == NC_NOERR;
  }
  [[nodiscard]] int var(const std::string& name) const {
    int v = 0;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR)
      throw InputError(path_, "variable " + name, "missing (expected a Capytaine dataset from capytaine.io.xarray)");
    return v;
  }
  /// Dimension names of a variable, in storage order.
  [[nodiscard]] std::vector<std::string> dims(const std::string& name) const {
    const int v = var(name);
    int n = 0;
    nc_inq_varndims(id_, v, &n);
    std::vector<int> ids(static_cast<std::size_t>(n));
    nc_inq_vardimid(id_, v, ids.data());
    std::vector<std::string> names;
    for (int d : ids) {
      std::array<char, NC_MAX_NAME + 1> buf{};
      nc_inq_dimname(id_, d, buf.data());
      names.emplace_back(buf.data());
    }
    return names;
  }
  [[nodiscard]] std::vector<std::size_t> shape(const std::string& name) const {
    const int v = var(name);
    int n = 0;
    nc_inq_varndims(id_, v, &n);
    std::vector<int> ids(static_cast<std::size_t>(n));
    nc_inq_vardimid(id_, v, ids.data());
    std::vector<std::size_t> lengths;
    for (int d : ids) {
      std::size_t len = 0;
      nc_inq_dimlen(id_, d, &len);
      lengths.push_back(len);
    }
    return lengths;
  }
  [[nodiscard]] std::vector<double> doubles(const std::string& name) const {
    const int v = var(name);
    // Numbers only: asked for doubles from string labels, the library reads the strings and
    // then fails the conversion without freeing them.
    nc_type type = 0;
    nc_inq_vartype(id_, v, &type);
    if (type < NC_BYTE || type > NC_UINT64 || type == NC_CHAR)
      throw InputError(path_, "variable " + name, "expected numbers (a numeric netCDF type)");
    const std::size_t count = value_count(name);
    std::vector<double> values(count);
    const int status = nc_get_var_double(id_, v, values.data());
    if (status != NC_NOERR) throw InputError(path_, "variable " + name, std::string("cannot be read as numbers: ") + nc_strerror(status));
    for (double x : values)
      if (!std::isfinite(x) && name != "water_depth")
        throw InputError(path_, "variable " + name, "has a non-finite value");
    return values;
  }
  [[nodiscard]] double scalar(const std::string& name) const {
    const auto v = doubles(name);
    if (v.size() != 1) throw InputError(path_, "variable " + name, fmt::format("expected a scalar, got {} values", v.size()));
    return v[0];
  }
  [[nodiscard]] std::vector<std::string> strings(const std::string& name) const {
    const int v = var(name);
    nc_type type = 0;
    nc_inq_vartype(id_, v, &type);
    if (type != NC_STRING) throw InputError(path_, "variable " + name, "expected string labels");
    const std::size_t count = value_count(name);
    std::vector<char*> raw(count, nullptr);
    if (nc_get_var_string(id_, v, raw.data()) != NC_NOERR) {
      nc_free_string(count, raw.data());  // what was read before the failure (the rest stays null)
      throw InputError(path_, "variable " + name, "cannot read the labels");
    }
    std::vector<std::string> out;
    for (char* p : raw) out.emplace_back(p ? p : "");
    nc_free_string(count, raw.data());
    return out;
  }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  /// The number of values of a variable, refused before anything is allocated when it is
  /// absurd: a header may declare dimensions of billions (or, multiplied, more than size_t
  /// holds) in a file of a few bytes. A Capytaine dataset of a thousand frequencies, a hundred
  /// directions and six DOFs has under a million values per variable.
  [[nodiscard]] std::size_t value_count(const std::string& name) const {
    constexpr std::size_t max_values = std::size_t{1} << 27;  // 1 GiB of doubles
    std::size_t count = 1;
    for (const std::size_t len : shape(name)) {
      if (len != 0 && count > max_values / len)
        throw InputError(path_, "variable " + name,
                         fmt::format("its dimensions ({}) give more than {} values: not a Capytaine dataset",
                                     fmt::join(shape(name), " x "), max_values));
      count *= len;
    }
    return count;
  }

  std::string path_;
  int id_ = -1;
};

/// Strided access to a variable by dimension name.
struct Indexed {
  std::vector<double> values;
  std::vector<std::string> dims;
  std::vector<std::size_t> shape;
  /// The position of dimension `dim`, whose length must be `length` (the coordinate or label
  /// count that indexes it): the file's header alone decides both, so a mismatch would
  /// otherwise index outside the values.
  [[nodiscard]] std::size_t axis(const NcFile& f, const std::string& var, const std::string& dim, std::size_t length) const {
    for (std::size_t k = 0; k < dims.size(); ++k)
      if (dims[k] == dim) {
        if (shape[k] != length)
          throw InputError(f.path(), "variable " + var,
                           fmt::format("dimension '{}' has length {}, expected {} (as its coordinate has)", dim, shape[k], length));
        return k;
      }
    throw InputError(f.path(), "variable " + var, "has no dimension '" + dim + "'");
  }
  [[nodiscard]] double at(const std::vector<std::pair<std::size_t, std::size_t>>& axis_index) const {
    std::vector<std::size_t> idx(dims.size(), 0);
    for (const auto& [a, i] : axis_index) idx[a] = i;
    std::size_t flat = 0;
    for (std::size_t k = 0; k < dims.size(); ++k) flat = flat * shape[k] + idx[k];
    return values[flat];
  }
};

Indexed read_indexed(const NcFile& f, const std::string& name, std::size_t expected_rank) {
  Indexed v{f.doubles(name), f.dims(name), f.shape(name)};
  if (v.dims.size() != expected_rank)
    throw InputError(f.path(), "variable " + name, fmt::format("expected {} dimensions, got {}", expected_rank, v.dims.size()));
  return v;
}

int dof_index(const NcFile& f, const std::string& var, const std::string& name) {
  static const std::array<const char*, 6> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (int k = 0; k < 6; ++k)
    if (lower == names[static_cast<std::size_t>(k)]) return k;
  throw InputError(f.path(), "variable " + var,
                   "DOF '" + name + "' is not a rigid-body DOF (expected Surge, Sway, Heave, Roll, Pitch, Yaw)");
}

}  // namespace

HydroDB read_capytaine(const std::string& path) {
  const NcFile f(path);
  HydroDB db;
  const std::vector<double> omega = f.doubles("omega");
  const std::vector<double> beta = f.doubles("wave_direction");
  if (omega.empty() || beta.empty()) throw InputError(path, "variable omega", "no frequencies or no wave directions");
  for (double w : omega)
    if (!(w > 0.0)) throw InputError(path, "variable omega", fmt::format("frequencies must be > 0 rad/s, got {}", w));
  for (double b : beta)
    if (std::abs(b) > 2.0 * std::numbers::pi + 1e-9)
      throw InputError(path, "variable wave_direction", fmt::format("value {} is not in radians (|beta| <= 2 pi expected)", b));

  // Sorted axes (Capytaine normally stores them ascending already).
  std::vector<std::size_t> order_w(omega.size()), order_b(beta.size());
  std::iota(order_w.begin(), order_w.end(), std::size_t{0});
  std::iota(order_b.begin(), order_b.end(), std::size_t{0});
  std::sort(order_w.begin(), order_w.end(), [&](std::size_t a, std::size_t b) { return omega[a] < omega[b]; });
  std::sort(order_b.begin(), order_b.end(), [&](std::size_t a, std::size_t b) { return beta[a] < beta[b]; });
  for (std::size_t k = 0; k < order_w.size(); ++k) {
    db.omega_rad_s.push_back(omega[order_w[k]]);
    if (k > 0 && !(db.omega_rad_s[k] > db.omega_rad_s[k - 1])) throw InputError(path, "variable omega", "repeated frequency");
  }
  for (std::size_t k = 0; k < order_b.size(); ++k) {
    db.heading_rad.push_back(beta[order_b[k]]);
    if (k > 0 && !(db.heading_rad[k] > db.heading_rad[k - 1])) throw InputError(path, "variable wave_direction", "repeated direction");
  }
  const std::size_t nw = db.omega_rad_s.size();
  const std::size_t nb = db.heading_rad.size();

  std::vector<int> radiating, influenced;
  for (const auto& s : f.strings("radiating_dof")) radiating.push_back(dof_index(f, "radiating_dof", s));
  for (const auto& s : f.strings("influenced_dof")) influenced.push_back(dof_index(f, "influenced_dof", s));

  // Radiation: A_ours(i = influenced, j = radiating).
  auto radiation = [&](const std::string& name, std::vector<Matrix6>& out) {
    const Indexed v = read_indexed(f, name, 3);
    const std::size_t aw = v.axis(f, name, "omega", nw), ar = v.axis(f, name, "radiating_dof", radiating.size()),
                      ai = v.axis(f, name, "influenced_dof", influenced.size());
    out.assign(nw, Matrix6::Zero());
    for (std::size_t k = 0; k < nw; ++k)
      for (std::size_t r = 0; r < radiating.size(); ++r)
        for (std::size_t i = 0; i < influenced.size(); ++i)
          out[k](influenced[i], radiating[r]) = v.at({{aw, order_w[k]}, {ar, r}, {ai, i}});
  };
  radiation("added_mass", db.added_mass);
  radiation("radiation_damping", db.radiation_damping);

  // Complex labels: which index of the `complex` dimension is the real part.
  std::size_t re = 0, im = 1, complex_count = 2;
  if (f.has("complex")) {
    const auto labels = f.strings("complex");
    complex_count = labels.size();
    const auto find = [&](const char* l) {
      const auto it = std::find(labels.begin(), labels.end(), l);
      if (it == labels.end()) throw InputError(path, "variable complex", "expected the labels 're' and 'im'");
      return static_cast<std::size_t>(it - labels.begin());
    };
    re = find("re");
    im = find("im");
  }
  auto excitation = [&](const std::string& name, std::vector<ComplexVector6>& out) {
    const Indexed v = read_indexed(f, name, 4);
    const std::size_t ac = v.axis(f, name, "complex", complex_count), aw = v.axis(f, name, "omega", nw),
                      ab = v.axis(f, name, "wave_direction", nb), ai = v.axis(f, name, "influenced_dof", influenced.size());
    out.assign(nw * nb, ComplexVector6::Zero());
    for (std::size_t k = 0; k < nw; ++k)
      for (std::size_t b = 0; b < nb; ++b)
        for (std::size_t i = 0; i < influenced.size(); ++i) {
          const double x = v.at({{ac, re}, {aw, order_w[k]}, {ab, order_b[b]}, {ai, i}});
          const double y = v.at({{ac, im}, {aw, order_w[k]}, {ab, order_b[b]}, {ai, i}});
          out[k * nb + b](influenced[i]) = std::complex<double>(x, -y);  // e^{-iwt} -> e^{+iwt}: conjugate
        }
  };
  std::string excitation_source = "excitation_force";
  if (f.has("excitation_force")) {
    excitation("excitation_force", db.excitation);
  } else {
    std::vector<ComplexVector6> fk, diffraction;
    excitation("Froude_Krylov_force", fk);
    excitation("diffraction_force", diffraction);
    db.excitation.resize(fk.size());
    for (std::size_t k = 0; k < fk.size(); ++k) db.excitation[k] = fk[k] + diffraction[k];
    excitation_source = "Froude_Krylov_force + diffraction_force";
  }

  auto matrix = [&](const std::string& name) {
    const Indexed v = read_indexed(f, name, 2);
    const std::size_t ai = v.axis(f, name, "influenced_dof", influenced.size()),
                      ar = v.axis(f, name, "radiating_dof", radiating.size());
    Matrix6 m = Matrix6::Zero();
    for (std::size_t i = 0; i < influenced.size(); ++i)
      for (std::size_t r = 0; r < radiating.size(); ++r) m(influenced[i], radiating[r]) = v.at({{ai, i}, {ar, r}});
    return m;
  };
  std::string extras;
  if (f.has("inertia_matrix")) {
    db.mass = matrix("inertia_matrix");
    extras += ", inertia_matrix";
  }
  if (f.has("hydrostatic_stiffness")) {
    db.hydrostatic_stiffness = matrix("hydrostatic_stiffness");
    extras += ", hydrostatic_stiffness";
  }
  db.rho_kg_m3 = f.has("rho") ? f.scalar("rho") : 1025.0;
  db.g_m_s2 = f.has("g") ? f.scalar("g") : 9.81;
  if (f.has("water_depth")) {
    const double h = f.scalar("water_depth");
    if (std::isfinite(h) && !(h > 0.0)) throw InputError(path, "variable water_depth", "expected > 0 or inf");
    db.depth_m = std::isfinite(h) ? h : std::numeric_limits<double>::infinity();
  }
  if (f.has("forward_speed") && f.scalar("forward_speed") != 0.0)
    throw InputError(path, "variable forward_speed", "only zero forward speed is supported");
  db.provenance.source = path;
  db.provenance.origin = DatabaseOrigin::capytaine;
  db.provenance.notes = "excitation = conj(" + excitation_source + ") (e^{-iwt} -> e^{+iwt}); A(i, j) = added_mass[omega, j, i]" +
                        extras + "; moments about Capytaine's rotation centre (not recorded in the file; taken as the origin)";
  return db;
}

}  // namespace workability::hydro
