#include "workability/sea_state_models.hpp"

#include <cmath>

#include "waves/statistics.hpp"

namespace workability::operability {

namespace {

class MoonpoolModel final : public SeaStateModel {
 public:
  explicit MoonpoolModel(std::shared_ptr<const response::moonpool::MoonpoolResponse> r) : response_(std::move(r)) {}

  std::optional<double> statistic(const Criterion& c, double heading_rad, const waves::Spectrum& s,
                                  std::vector<std::string>&) const override {
    if (c.response != Response::moonpool_relative_motion) return std::nullopt;
    const auto& headings = response_->heading_rad;
    for (std::size_t ib = 0; ib < headings.size(); ++ib)
      if (std::abs(headings[ib] - heading_rad) < 1e-6)
        return waves::statistic_value(c.statistic, response::moonpool::relative_motion_statistics(*response_, ib, s).moments);
    return std::nullopt;  // a heading the water column was not computed at: not this model's
  }

 private:
  std::shared_ptr<const response::moonpool::MoonpoolResponse> response_;
};

}  // namespace

std::shared_ptr<const SeaStateModel> moonpool_model(std::shared_ptr<const response::moonpool::MoonpoolResponse> response) {
  return std::make_shared<MoonpoolModel>(std::move(response));
}

}  // namespace workability::operability
