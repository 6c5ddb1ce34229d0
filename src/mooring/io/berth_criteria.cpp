#include "mooring/io/berth_criteria.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace workability::mooring {

BerthCriteria berth_criteria(const operability::CriteriaSet& set) {
  BerthCriteria out;
  for (std::size_t i = 0; i < set.criteria.size(); ++i) {
    const operability::Criterion& c = set.criteria[i];
    const std::string where = fmt::format("field criterion[{}]", i);
    if (c.response == operability::Response::line_utilisation) {
      out.max_line_utilisation = c.stop_limit;  // the reader holds its statistic to record-max
      continue;
    }
    if (c.response == operability::Response::fender_utilisation) {
      out.max_fender_utilisation = c.stop_limit;
      continue;
    }
    if (c.response != operability::Response::motion)
      throw InputError(set.file, where + ".response",
                       fmt::format("criterion \"{}\": a berth takes rigid-body motions (surge .. yaw), line-utilisation and fender-utilisation only", c.name));
    const waves::Statistic s = c.statistic.statistic;
    if (s != waves::Statistic::significant && s != waves::Statistic::characteristic && s != waves::Statistic::rms)
      throw InputError(set.file, where + ".statistic",
                       fmt::format("criterion \"{}\": a berth judges a record by significant, characteristic or rms", c.name));
    // The names berth-limits gives its own criteria and the set's row name the rows of
    // limiting_hs.csv too.
    for (const char* reserved : {"all", "surge_peak_to_peak", "sway_peak_to_peak", "line_utilisation", "fender_force",
                                 "fender_utilisation"})
      if (c.name == reserved)
        throw InputError(set.file, where + ".name",
                         fmt::format("criterion \"{}\": the name is berth-limits' own (it names rows of limiting_hs.csv)", c.name));
    MotionCriterion m;
    m.name = c.name;
    m.dof = static_cast<int>(c.dof);
    m.statistic = s;
    m.limit = c.stop_limit;
    out.motions.push_back(m);
  }
  return out;
}

}  // namespace workability::mooring
