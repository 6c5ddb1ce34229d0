#include "mooring/io/berth_reader.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace workability::mooring {

namespace {
Eigen::Vector3d point(const TomlTable& t, const char* key) {
  const std::vector<double> v = t.numbers(key);
  if (v.size() != 3) throw InputError(t.file(), "field " + t.field(key), fmt::format("expected [x, y, z] in m, got {} numbers", v.size()));
  return {v[0], v[1], v[2]};
}

std::string name_of(const TomlTable& t, std::set<std::string>& seen, const char* what) {
  const std::string n = t.string("name");
  bool ok = !n.empty() && n.size() <= 64;
  for (char c : n) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-');
  if (!ok)
    throw InputError(t.file(), "field " + t.field("name"),
                     fmt::format("{} name \"{}\": expected 1 to 64 of A-Z a-z 0-9 . _ - (it names CSV columns)", what, n));
  if (!seen.insert(n).second)
    throw InputError(t.file(), "field " + t.field("name"), fmt::format("{} name \"{}\" appears twice", what, n));
  return n;
}

/// A curve from 0: x ascending from exactly 0, y from exactly 0 and never decreasing.
void check_curve(const TomlTable& t, const char* x_key, const std::vector<double>& x, const char* y_key,
                 const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2 || x.size() > max_curve_points)
    throw InputError(t.file(), "field " + t.field(x_key),
                     fmt::format("{} and {} must have the same 2 to {} points, got {} and {}", x_key, y_key, max_curve_points,
                                 x.size(), y.size()));
  if (x.front() != 0.0 || y.front() != 0.0)
    throw InputError(t.file(), "field " + t.field(x_key), fmt::format("the curve must start at ({} 0, {} 0)", x_key, y_key));
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1]))
      throw InputError(t.file(), "field " + t.field(x_key),
                       fmt::format("not ascending: {:g} follows {:g}", x[i], x[i - 1]));
    if (y[i] < y[i - 1])
      throw InputError(t.file(), "field " + t.field(y_key),
                       fmt::format("not monotone: {:g} follows {:g} (a force or tension that falls as the deflection grows)",
                                   y[i], y[i - 1]));
  }
}
}  // namespace

Berth read_berth(const std::string& path) {
  const TomlTable root = TomlTable::read_file(path);
  root.check_keys({"name", "description", "water_depth_m", "line", "fender", "bound_long_waves", "long_waves"});
  Berth b;
  b.name = root.contains("name") ? root.string("name") : path;
  b.file = path;
  b.water_depth_m = root.number("water_depth_m");
  if (!(b.water_depth_m > 0.0))
    throw InputError(path, "field water_depth_m", fmt::format("must be > 0 m, got {:g}", b.water_depth_m));
  const auto lines = root.contains("line") ? root.tables("line") : std::vector<TomlTable>{};
  const auto fenders = root.contains("fender") ? root.tables("fender") : std::vector<TomlTable>{};
  if (lines.size() > max_berth_lines)
    throw InputError(path, "field line", fmt::format("{} lines; at most {}", lines.size(), max_berth_lines));
  if (fenders.size() > max_berth_fenders)
    throw InputError(path, "field fender", fmt::format("{} fenders; at most {}", fenders.size(), max_berth_fenders));
  if (lines.empty() && fenders.empty()) throw InputError(path, "field line", "no [[line]] and no [[fender]]: nothing holds the ship");
  std::set<std::string> names;
  for (const TomlTable& t : lines) {
    t.check_keys({"name", "fairlead_m", "bollard_m", "length_m", "ea_n", "strain", "tension_kn", "breaking_load_kn",
                  "weight_n_per_m"});
    MooringLine l;
    l.name = name_of(t, names, "line");
    l.fairlead_body_m = point(t, "fairlead_m");
    l.bollard_earth_m = point(t, "bollard_m");
    l.unstretched_length_m = t.number("length_m");
    if (!(l.unstretched_length_m > 0.0))
      throw InputError(path, "field " + t.field("length_m"),
                       fmt::format("line \"{}\": an unstretched length of {:g} m; it must be > 0", l.name, l.unstretched_length_m));
    if (t.contains("strain")) {
      LoadExtension c;
      c.strain = t.numbers("strain");
      const std::vector<double> kn = t.numbers("tension_kn");
      check_curve(t, "strain", c.strain, "tension_kn", kn);
      for (double v : kn) c.tension_n.push_back(v * 1e3);
      if (!(c.tension_n.back() > 0.0))
        throw InputError(path, "field " + t.field("tension_kn"), "the curve never carries load");
      l.curve.push_back(std::move(c));
      if (t.contains("ea_n")) throw InputError(path, "field " + t.field("ea_n"), "give ea_n or a strain/tension_kn curve, not both");
    } else {
      l.axial_stiffness_n = t.number("ea_n");
      if (!(l.axial_stiffness_n > 0.0))
        throw InputError(path, "field " + t.field("ea_n"), fmt::format("must be > 0 N, got {:g}", l.axial_stiffness_n));
    }
    if (t.contains("weight_n_per_m")) {
      // An elastic catenary from an anchor on the seabed (docs/formats/berth.md).
      l.weight_n_per_m = t.number("weight_n_per_m");
      if (!(l.weight_n_per_m > 0.0))
        throw InputError(path, "field " + t.field("weight_n_per_m"), fmt::format("must be > 0 N/m, got {:g}", l.weight_n_per_m));
      if (!l.curve.empty())
        throw InputError(path, "field " + t.field("weight_n_per_m"), "a catenary line takes ea_n, not a strain/tension_kn curve");
      if (!(l.fairlead_body_m.z() > l.bollard_earth_m.z()))
        throw InputError(path, "field " + t.field("bollard_m"), fmt::format("line \"{}\": a catenary's anchor must lie below its fairlead", l.name));
      if (!(l.axial_stiffness_n > 0.0))
        throw InputError(path, "field " + t.field("ea_n"), fmt::format("line \"{}\": a catenary needs ea_n", l.name));
      // Its shape at rest must exist (Newton converges from any sensible geometry).
      try {
        const Eigen::Vector3d d = l.bollard_earth_m - l.fairlead_body_m;
        (void)catenary_tension({l.unstretched_length_m, l.weight_n_per_m, l.axial_stiffness_n}, std::hypot(d.x(), d.y()), -d.z());
      } catch (const std::invalid_argument&) {
        throw InputError(path, "field " + t.field("length_m"),
                         fmt::format("line \"{}\": no catenary reaches from the anchor to the fairlead at rest", l.name));
      }
    }
    if (l.bollard_earth_m.z() < -b.water_depth_m - 1e-6)
      throw InputError(path, "field " + t.field("bollard_m"),
                       fmt::format("line \"{}\": z = {:g} m is below the seabed ({:g} m)", l.name, l.bollard_earth_m.z(), -b.water_depth_m));
    l.breaking_load_n = 1e3 * t.number("breaking_load_kn");
    if (!(l.breaking_load_n > 0.0))
      throw InputError(path, "field " + t.field("breaking_load_kn"), fmt::format("must be > 0 kN, got {:g}", l.breaking_load_n / 1e3));
    b.lines.push_back(std::move(l));
  }
  for (const TomlTable& t : fenders) {
    t.check_keys({"name", "contact_m", "face_m", "normal", "deflection_m", "force_kn", "friction"});
    Fender f;
    f.name = name_of(t, names, "fender");
    f.contact_body_m = point(t, "contact_m");
    f.face_earth_m = t.contains("face_m") ? point(t, "face_m") : f.contact_body_m;
    const Eigen::Vector3d n = point(t, "normal");
    if (!(n.norm() > 0.0)) throw InputError(path, "field " + t.field("normal"), "a zero vector: give the quay's outward normal");
    f.normal = n.normalized();
    f.deflection_m = t.numbers("deflection_m");
    const std::vector<double> kn = t.numbers("force_kn");
    check_curve(t, "deflection_m", f.deflection_m, "force_kn", kn);
    for (double v : kn) f.force_n.push_back(v * 1e3);
    f.friction = t.optional_number("friction").value_or(0.0);
    if (f.friction < 0.0 || f.friction > 1.0)
      throw InputError(path, "field " + t.field("friction"), fmt::format("must be in [0, 1], got {:g}", f.friction));
    b.fenders.push_back(std::move(f));
  }
  b.bound_long_waves = root.optional_boolean("bound_long_waves").value_or(true);
  if (const auto lw = root.optional_table("long_waves")) {
    lw->check_keys({"frequency_hz", "density_m2_per_hz", "direction_deg", "components", "source"});
    LongWaveSpectrum s;
    s.frequency_hz = lw->numbers("frequency_hz");
    s.density_m2_per_hz = lw->numbers("density_m2_per_hz");
    const std::string ff = "field " + lw->field("frequency_hz"), fd = "field " + lw->field("density_m2_per_hz");
    if (s.frequency_hz.size() < 2 || s.frequency_hz.size() > max_curve_points)
      throw InputError(path, ff, fmt::format("{} frequencies; give 2 to {}", s.frequency_hz.size(), max_curve_points));
    if (s.density_m2_per_hz.size() != s.frequency_hz.size())
      throw InputError(path, fd, fmt::format("{} densities for {} frequencies", s.density_m2_per_hz.size(), s.frequency_hz.size()));
    for (std::size_t i = 0; i < s.frequency_hz.size(); ++i) {
      if (!(s.frequency_hz[i] > 0.0) || (i > 0 && !(s.frequency_hz[i] > s.frequency_hz[i - 1])))
        throw InputError(path, ff, fmt::format("must be > 0 and ascending: {:g} at position {}", s.frequency_hz[i], i + 1));
      if (s.density_m2_per_hz[i] < 0.0)
        throw InputError(path, fd, fmt::format("a negative density, {:g} m^2/Hz, at position {}", s.density_m2_per_hz[i], i + 1));
    }
    // Long waves are slow: above 0.05 Hz (20 s) the first-order database already holds them.
    if (s.frequency_hz.back() > 0.05)
      throw InputError(path, ff, fmt::format("{:g} Hz: long waves end at 0.05 Hz (periods from 20 s); shorter waves belong to the sea state",
                                             s.frequency_hz.back()));
    s.heading_rad = lw->number("direction_deg") * std::numbers::pi / 180.0;
    const auto n = lw->optional_integer("components").value_or(100);
    if (n < 1 || static_cast<std::size_t>(n) > max_long_wave_components)
      throw InputError(path, "field " + lw->field("components"), fmt::format("{}: give 1 to {}", n, max_long_wave_components));
    s.components = static_cast<std::size_t>(n);
    b.long_waves = std::move(s);
  }
  return b;
}

void require_water_under_keel(const Berth& berth, const std::string& file, double draught_m) {
  if (!(berth.water_depth_m > draught_m))
    throw InputError(file, "field water_depth_m",
                     fmt::format("{:g} m of water leaves no clearance under the keel: the ship's draught is {:g} m", berth.water_depth_m, draught_m));
}

}  // namespace workability::mooring
