// The sea-state models the study builds from a vessel folder (workability/limiting_hs.hpp,
// SeaStateModel): each adapts a response-stage model to the criteria it answers.
#pragma once

#include <memory>

#include "response/moonpool/moonpool_response.hpp"
#include "workability/limiting_hs.hpp"

namespace workability::operability {

/// The moonpool water column (docs/method.md section 2): answers the moonpool relative-motion
/// criterion from the amplitude-dependent response functions at the sea state's Hs, for the
/// headings it was computed at.
[[nodiscard]] std::shared_ptr<const SeaStateModel> moonpool_model(
    std::shared_ptr<const response::moonpool::MoonpoolResponse> response);

}  // namespace workability::operability
