#include "services/servo/strategy.hpp"

#include <cmath>

namespace tweezers::servo {

void StrategyLogic::reset() noexcept {
  strategy_ = p_.fixed;
  phase_ = 1;
  seen_ = 0;
  sum_dv_ = 0.0;
}

Strategy StrategyLogic::update(const ImagePoint& target) noexcept {
  if (!target.valid) return strategy_;
  if (strategy_ == Strategy::kNone) {
    sum_dv_ += target.dv;
    ++seen_;
    if (seen_ >= p_.detect_frames) {
      const double mean_dv = sum_dv_ / seen_;
      if (mean_dv < -p_.vertical_speed) {
        strategy_ = Strategy::kUpward;
      } else if (mean_dv > p_.vertical_speed) {
        strategy_ = Strategy::kDownward;
      } else {
        strategy_ = Strategy::kPlane;
      }
    }
  }
  if (strategy_ == Strategy::kUpward && phase_ == 1 &&
      std::hypot(target.du, target.dv) < p_.phase2_speed) {
    phase_ = 2;
  }
  return strategy_;
}

}  // namespace tweezers::servo
