#include "services/servo/strategy.hpp"

#include <cmath>

namespace tweezers::servo {

void StrategyLogic::reset() noexcept {
  strategy_ = p_.fixed;
  phase_ = 1;
  seen_ = 0;
}

Strategy StrategyLogic::update(const ImagePoint& target, std::uint64_t stamp_ns) noexcept {
  if (!target.valid) return strategy_;
  const auto span = static_cast<std::size_t>(p_.detect_frames);
  ring_[static_cast<std::size_t>(seen_) % (span + 1)] = {target.u, target.v, stamp_ns};
  ++seen_;
  // Image velocity over the window: this frame against the one detect_frames back (or
  // the first, while fewer have been seen).
  const auto back =
      static_cast<std::size_t>(seen_ > p_.detect_frames ? seen_ - 1 - p_.detect_frames : 0);
  const Sample& a = ring_[back % (span + 1)];
  const Sample& b = ring_[static_cast<std::size_t>(seen_ - 1) % (span + 1)];
  const bool timed = b.ns > a.ns;
  const double dt = timed ? static_cast<double>(b.ns - a.ns) * 1e-9 : 0.0;
  const double du = timed ? (b.u - a.u) / dt : 0.0;
  const double dv = timed ? (b.v - a.v) / dt : 0.0;
  if (strategy_ == Strategy::kNone && seen_ >= p_.detect_frames && timed) {
    if (dv < -p_.vertical_speed) {
      strategy_ = Strategy::kUpward;
    } else if (dv > p_.vertical_speed) {
      strategy_ = Strategy::kDownward;
    } else if (p_.air_row_px > 0.0 && b.v < p_.air_row_px) {
      strategy_ = Strategy::kDownward;
    } else {
      strategy_ = Strategy::kPlane;
    }
  }
  if (strategy_ == Strategy::kUpward && phase_ == 1 && seen_ > p_.detect_frames && timed &&
      std::hypot(du, dv) < p_.phase2_speed) {
    phase_ = 2;
  }
  return strategy_;
}

}  // namespace tweezers::servo
