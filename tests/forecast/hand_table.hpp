// The hand-made response table both forecast test files judge against, its values known in
// closed form: heave 0.5 m per metre of Hs everywhere (stop 2 m: reached at Hs = 4 m); roll
// 0.5 / 2.0 / 0.5 deg per metre at 0 / 90 / 180 deg (stop 5 deg: Hs = 2.5 m in beam seas);
// Tz 6, 8 and 10 s; Hs 1 to 4 m.
#pragma once

#include <numbers>

#include "workability/response_table.hpp"

namespace workability::test {

inline operability::ResponseTable hand_table() {
  constexpr double deg = std::numbers::pi / 180.0;
  operability::ResponseTable t;
  t.heading_rad = {0.0, 90 * deg, 180 * deg};
  t.period_s = {6.0, 8.0, 10.0};
  t.hs_m = {1.0, 2.0, 3.0, 4.0};
  t.period_kind = waves::PeriodKind::tz;
  t.criteria = {"heave", "roll"};
  t.units = {"m", "deg"};
  t.unit_to_si = {1.0, deg};
  t.stop_limit = {2.0, 5.0 * deg};
  t.value.assign(3 * 3 * 4 * 2, 0.0);
  const double roll_per_m[3] = {0.5, 2.0, 0.5};
  for (std::size_t ih = 0; ih < 3; ++ih)
    for (std::size_t ip = 0; ip < 3; ++ip)
      for (std::size_t is = 0; is < 4; ++is) {
        t.value[t.index(ih, ip, is, 0)] = 0.5 * t.hs_m[is];
        t.value[t.index(ih, ip, is, 1)] = roll_per_m[ih] * t.hs_m[is] * deg;
      }
  return t;
}

}  // namespace workability::test
