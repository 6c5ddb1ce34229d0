#include "hydro/hull_extent.hpp"

#include <algorithm>

namespace workability::hydro {
namespace {
double widest(const HullSection& s) {
  return s.half_breadth_m.empty() ? 0.0 : *std::max_element(s.half_breadth_m.begin(), s.half_breadth_m.end());
}
}  // namespace

double max_half_breadth_at(const VesselModel& vessel, double station) {
  const auto& sections = vessel.sections;
  if (sections.empty() || station < sections.front().station || station > sections.back().station) return 0.0;
  for (std::size_t i = 1; i < sections.size(); ++i) {
    const HullSection& a = sections[i - 1];
    const HullSection& b = sections[i];
    if (station <= b.station) {
      const double span = b.station - a.station;
      const double f = span > 0.0 ? (station - a.station) / span : 0.0;
      return (1.0 - f) * widest(a) + f * widest(b);
    }
  }
  return widest(sections.back());
}

}  // namespace workability::hydro
