#include "response/moonpool/moonpool.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hydro/vessel.hpp"

namespace workability::response::moonpool {

const char* to_string(MoonpoolShape shape) {
  switch (shape) {
    case MoonpoolShape::circular: return "circular";
    case MoonpoolShape::rectangular: return "rectangular";
  }
  return "circular";
}

std::optional<MoonpoolShape> parse_moonpool_shape(const std::string& text) {
  if (text == "circular") return MoonpoolShape::circular;
  if (text == "rectangular") return MoonpoolShape::rectangular;
  return std::nullopt;
}

std::vector<std::string> validate(const Moonpool& m) {
  std::vector<std::string> out;
  auto rule = [&out](const char* field, double value, const char* text) {
    out.push_back(fmt::format("{} = {} violates {}", field, value, text));
  };
  auto finite = [](double v) { return std::isfinite(v); };
  if (m.shape == MoonpoolShape::circular) {
    if (!(finite(m.diameter_m) && m.diameter_m > 0.0)) rule("diameter_m", m.diameter_m, "diameter_m > 0 (circular)");
  } else {
    if (!(finite(m.length_m) && m.length_m > 0.0)) rule("length_m", m.length_m, "length_m > 0 (rectangular)");
    if (!(finite(m.breadth_m) && m.breadth_m > 0.0)) rule("breadth_m", m.breadth_m, "breadth_m > 0 (rectangular)");
  }
  if (!(finite(m.station) && m.station >= 0.0 && m.station <= 20.0))
    rule("station", m.station, "0 <= station <= 20 (0 = AP, 20 = FP)");
  if (!finite(m.offset_m)) rule("offset_m", m.offset_m, "a finite offset");
  if (!(finite(m.keel_draught_m) && m.keel_draught_m > 0.0))
    rule("keel_draught_m", m.keel_draught_m, "keel_draught_m > 0");
  if (!(finite(m.kappa) && m.kappa >= 0.3 && m.kappa <= 0.7))
    rule("kappa", m.kappa, "0.3 <= kappa <= 0.7 (piston-mode added-mass factor, about 0.41-0.48)");
  if (m.added_mass_kg && !(finite(*m.added_mass_kg) && *m.added_mass_kg > 0.0))
    rule("added_mass_kg", *m.added_mass_kg, "added_mass_kg > 0");
  if (!(finite(m.quadratic_loss_coefficient) && m.quadratic_loss_coefficient >= 0.0 &&
        m.quadratic_loss_coefficient <= 10.0))
    rule("quadratic_loss_coefficient", m.quadratic_loss_coefficient, "0 <= quadratic_loss_coefficient <= 10");
  if (!(finite(m.linear_damping_ratio) && m.linear_damping_ratio >= 0.0 && m.linear_damping_ratio < 1.0))
    rule("linear_damping_ratio", m.linear_damping_ratio, "0 <= linear_damping_ratio < 1");
  if (out.empty() && m.quadratic_loss_coefficient == 0.0 && m.linear_damping_ratio == 0.0)
    rule("quadratic_loss_coefficient", 0.0,
         "quadratic_loss_coefficient > 0 or linear_damping_ratio > 0 (an undamped column has no periodic response at "
         "resonance)");
  return out;
}

double opening_area_m2(const Moonpool& m) {
  if (m.shape == MoonpoolShape::circular) return std::numbers::pi * m.diameter_m * m.diameter_m / 4.0;
  return m.length_m * m.breadth_m;
}

double column_added_mass_kg(const Moonpool& m, double rho_kg_m3) {
  if (m.added_mass_kg) return *m.added_mass_kg;
  const double area = opening_area_m2(m);
  // The outer water set in motion below the opening behaves as an extra column length
  // kappa sqrt(A) (Fukuda 1977; Aalbers 1984; DNV-RP-H103 7.2).
  return rho_kg_m3 * area * m.kappa * std::sqrt(area);
}

double piston_natural_period_s(const Moonpool& m, double rho_kg_m3, double g_m_s2) {
  const double area = opening_area_m2(m);
  const double mass = rho_kg_m3 * area * m.keel_draught_m + column_added_mass_kg(m, rho_kg_m3);
  return 2.0 * std::numbers::pi * std::sqrt(mass / (rho_kg_m3 * g_m_s2 * area));
}

Eigen::Vector2d moonpool_position_m(const Moonpool& m, double lpp_m) {
  return {hydro::station_to_x(m.station, lpp_m), m.offset_m};
}

}  // namespace workability::response::moonpool
