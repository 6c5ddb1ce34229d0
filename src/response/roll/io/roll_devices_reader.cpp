#include "response/roll/io/roll_devices_reader.hpp"

#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/toml_file.hpp"

namespace workability::response::roll {

const char* to_string(DampingMethod m) {
  switch (m) {
    case DampingMethod::ikeda:
      return "ikeda";
    case DampingMethod::simplified_ikeda:
      return "simplified-ikeda";
    case DampingMethod::none:
      return "none";
  }
  return "?";
}

DampingMethod parse_damping_method(const std::string& text, const std::string& file, const std::string& where) {
  if (text == "ikeda") return DampingMethod::ikeda;
  if (text == "simplified-ikeda") return DampingMethod::simplified_ikeda;
  if (text == "none") return DampingMethod::none;
  throw InputError(file, where, fmt::format("unknown roll damping method \"{}\"; expected one of ikeda, "
                                            "simplified-ikeda, none",
                                            text));
}

namespace {
double positive(const TomlTable& t, const char* key) {
  const double v = t.number(key);
  if (!(v > 0.0)) throw InputError(t.file(), t.field(key), fmt::format("must be > 0, got {}", v));
  return v;
}
double non_negative(const TomlTable& t, const char* key, double fallback) {
  const double v = t.optional_number(key).value_or(fallback);
  if (!(v >= 0.0)) throw InputError(t.file(), t.field(key), fmt::format("must be >= 0, got {}", v));
  return v;
}
}  // namespace

RollDevices read_roll_devices(const std::string& folder) {
  return read_roll_devices(TomlTable::read_file((std::filesystem::path(folder) / "vessel.toml").string()));
}

RollDevices read_roll_devices(const hydro::VesselModel& vessel) {
  if (!vessel.manifest) return RollDevices{};
  const TomlTable& root = *vessel.manifest;
  RollDevices d = read_roll_devices(root);
  const std::string& path = root.file();
  if (d.bilge_keels) {
    const TomlTable bk = root.table("bilge_keels");
    if (d.bilge_keels->length_m > vessel.lpp_m)
      throw InputError(path, "field " + bk.field("length_m"),
                       fmt::format("{:g} m is longer than the hull ({:g} m between perpendiculars)",
                                   d.bilge_keels->length_m, vessel.lpp_m));
    if (d.bilge_keels->height_m >= 0.25 * vessel.breadth_m)
      throw InputError(path, "field " + bk.field("height_m"),
                       fmt::format("{:g} m is a quarter of the breadth ({:g} m) or more: not a bilge keel",
                                   d.bilge_keels->height_m, vessel.breadth_m));
  }
  if (d.tank) {
    const TomlTable t = root.table("anti_roll_tank");
    if (d.tank->tank_length_m > vessel.lpp_m)
      throw InputError(path, "field " + t.field("tank_length_m"),
                       fmt::format("{:g} m is longer than the hull ({:g} m)", d.tank->tank_length_m, vessel.lpp_m));
    const double span = d.tank->centre_distance_m + d.tank->wing_tank_width_m;
    if (span > vessel.breadth_m)
      throw InputError(path, "field " + t.field("centre_distance_m"),
                       fmt::format("the wing tanks span {:g} m (centre distance plus one tank width), more than the "
                                   "breadth {:g} m", span, vessel.breadth_m));
  }
  return d;
}

RollDevices read_roll_devices(const TomlTable& root) {
  const std::string& path = root.file();
  RollDevices d;
  d.file = path;
  if (auto bk = root.optional_table("bilge_keels")) {
    bk->check_keys({"length_m", "height_m"});
    d.bilge_keels = BilgeKeels{positive(*bk, "length_m"), positive(*bk, "height_m")};
  }
  if (auto t = root.optional_table("anti_roll_tank")) {
    t->check_keys({"wing_tank_width_m", "tank_length_m", "duct_height_m", "centre_distance_m", "fluid_height_m",
                   "wing_tank_height_m", "duct_centre_above_keel_m", "fluid_density_kg_m3", "linear_loss_mu_1_s",
                   "quadratic_loss_coefficient"});
    tank::UTankGeometry g;
    g.wing_tank_width_m = positive(*t, "wing_tank_width_m");
    g.tank_length_m = positive(*t, "tank_length_m");
    g.duct_height_m = positive(*t, "duct_height_m");
    g.centre_distance_m = positive(*t, "centre_distance_m");
    g.fluid_height_m = positive(*t, "fluid_height_m");
    g.wing_tank_height_m = positive(*t, "wing_tank_height_m");
    g.fluid_density_kg_m3 = t->optional_number("fluid_density_kg_m3").value_or(1025.0);
    g.linear_loss_mu_1_s = non_negative(*t, "linear_loss_mu_1_s", 0.0);
    g.quadratic_loss_coefficient = non_negative(*t, "quadratic_loss_coefficient", 0.0);
    d.tank_duct_centre_above_keel_m = non_negative(*t, "duct_centre_above_keel_m", 0.0);
    throw_if_invalid(tank::validate(g), path, "anti_roll_tank");
    d.tank = g;
  }
  if (auto r = root.optional_table("roll_damping")) {
    r->check_keys({"method", "sharp_cornered", "reference_roll_amplitude_deg", "kinematic_viscosity_m2_s",
                   "additional_linear_fraction_of_critical"});
    if (auto m = r->optional_string("method")) d.settings.method = parse_damping_method(*m, path, r->field("method"));
    d.settings.sharp_cornered = r->optional_boolean("sharp_cornered").value_or(false);
    if (r->contains("reference_roll_amplitude_deg"))
      d.settings.reference_roll_amplitude_rad = positive(*r, "reference_roll_amplitude_deg") * std::numbers::pi / 180.0;
    if (r->contains("kinematic_viscosity_m2_s"))
      d.settings.kinematic_viscosity_m2_s = positive(*r, "kinematic_viscosity_m2_s");
    d.settings.additional_linear_fraction_of_critical =
        non_negative(*r, "additional_linear_fraction_of_critical", 0.0);
  }
  return d;
}

}  // namespace workability::response::roll
