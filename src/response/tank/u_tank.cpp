#include "response/tank/u_tank.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace workability::response::tank {

std::vector<std::string> validate(const UTankGeometry& t) {
  std::vector<std::string> problems;
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      problems.push_back(fmt::format("{} = {} violates {} > 0", name, v, name));
  };
  positive(t.wing_tank_width_m, "wing_tank_width_m");
  positive(t.tank_length_m, "tank_length_m");
  positive(t.duct_height_m, "duct_height_m");
  positive(t.centre_distance_m, "centre_distance_m");
  positive(t.fluid_height_m, "fluid_height_m");
  positive(t.fluid_density_kg_m3, "fluid_density_kg_m3");
  if (!(t.linear_loss_mu_1_s >= 0.0))
    problems.push_back(fmt::format("linear_loss_mu_1_s = {} violates >= 0", t.linear_loss_mu_1_s));
  if (!(t.quadratic_loss_coefficient >= 0.0))
    problems.push_back(
        fmt::format("quadratic_loss_coefficient = {} violates >= 0", t.quadratic_loss_coefficient));
  if (!(t.wing_tank_height_m > t.fluid_height_m))
    problems.push_back(fmt::format("wing_tank_height_m = {} violates wing_tank_height_m > "
                                   "fluid_height_m (= {})",
                                   t.wing_tank_height_m, t.fluid_height_m));
  if (!(t.centre_distance_m > t.wing_tank_width_m))
    problems.push_back(fmt::format("centre_distance_m = {} violates centre_distance_m > "
                                   "wing_tank_width_m (= {})",
                                   t.centre_distance_m, t.wing_tank_width_m));
  return problems;
}

UTankCoefficients tank_coefficients(const UTankGeometry& t, double g) {
  UTankCoefficients c;
  const double br = t.wing_tank_width_m, w = t.centre_distance_m, hd = t.duct_height_m, h0 = t.fluid_height_m;
  c.q_kg_m = t.fluid_density_kg_m3 * br * w * w * t.tank_length_m / 2.0;
  c.a_phi = c.q_kg_m * (t.duct_depth_below_roll_axis_m + h0);
  c.c_phi = c.q_kg_m * g;
  c.a_tau = c.q_kg_m * (w * br / (2.0 * hd) + h0);
  c.b_tau = c.q_kg_m * t.linear_loss_mu_1_s * br * (w / (2.0 * hd * hd) + h0 / br);
  c.b_tau2 = c.q_kg_m * t.quadratic_loss_coefficient * br * br * w / (8.0 * hd * hd);
  c.c_tau = c.q_kg_m * g;
  return c;
}

double tank_natural_frequency(const UTankGeometry& t, double g) {
  return std::sqrt(g / (t.fluid_height_m + t.centre_distance_m * t.wing_tank_width_m / (2.0 * t.duct_height_m)));
}

std::complex<double> tank_angle_per_roll(const UTankCoefficients& c, double w, double b_tau_eq) {
  const std::complex<double> den(c.c_tau - w * w * c.a_tau, w * b_tau_eq);
  return (c.c_phi - w * w * c.a_phi) / den;
}

std::complex<double> tank_roll_impedance(const UTankCoefficients& c, double w, double b_tau_eq) {
  return (c.c_phi - w * w * c.a_phi) * tank_angle_per_roll(c, w, b_tau_eq);
}

double static_gm_loss_m(const UTankGeometry& t, double volume, double rho_sea) {
  const UTankCoefficients c = tank_coefficients(t, 1.0);
  return c.q_kg_m / (rho_sea * volume);
}

double tank_angle_limit_rad(const UTankGeometry& t) {
  const double headroom = std::min(t.fluid_height_m, t.wing_tank_height_m - t.fluid_height_m);
  return 2.0 * std::max(headroom, 0.0) / t.centre_distance_m;
}

}  // namespace workability::response::tank
