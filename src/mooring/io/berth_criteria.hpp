// A criteria file (docs/formats/criteria.md) as the criteria of a berthed ship: the Sea21
// tables (criteria/sea21-container.toml, criteria/sea21-bulk-carrier.toml) name rigid-body
// motions with the characteristic statistic, 2 sqrt(2) RMS, and a berth's file may add the
// worst line's utilisation over the record (docs/mooring.md, "Limits at a berth").
#pragma once

#include <vector>

#include "mooring/berth_limits.hpp"
#include "workability/criteria.hpp"

namespace workability::mooring {

/// One MotionCriterion per motion criterion, and `line-utilisation` (statistic record-max) as
/// the line utilisation limit. InputError naming the criteria file and the criterion's field for
/// any other response, or a motion statistic other than significant, characteristic or rms (a
/// berthed ship's record is judged by its standard deviation; an MPM needs a count of
/// oscillations a berth record does not define).
[[nodiscard]] BerthCriteria berth_criteria(const operability::CriteriaSet& set);

}  // namespace workability::mooring
