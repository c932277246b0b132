#include "services/servo/grasp.hpp"

#include <cmath>

namespace tweezers::servo {

namespace {
double seconds(std::uint64_t from, std::uint64_t to) noexcept {
  return to > from ? static_cast<double>(to - from) * 1e-9 : 0.0;
}
}  // namespace

void GraspMachine::reset() noexcept {
  state_ = GraspState::kWait;
  reason_ = "";
  first_seen_ns_ = last_seen_ns_ = entered_ns_ = last_ns_ = 0;
  last_gap_ = 0.0;
  gap_moving_ = false;
}

void GraspMachine::fail(const char* why) noexcept {
  state_ = GraspState::kFailed;
  reason_ = why;
}

double GraspMachine::since_seen(std::uint64_t now_ns) const noexcept {
  return first_seen_ns_ == 0 ? 0.0 : seconds(first_seen_ns_, now_ns);
}

GraspState GraspMachine::update(const GraspInput& in) noexcept {
  const double dt = last_ns_ == 0 ? 0.0 : seconds(last_ns_, in.now_ns);
  const double gap_speed = dt > 0.0 ? (in.grip_opening - last_gap_) / dt : 0.0;
  last_ns_ = in.now_ns;
  last_gap_ = in.grip_opening;
  if (in.target_valid) last_seen_ns_ = in.now_ns;

  const bool lost =
      !in.target_valid && last_seen_ns_ != 0 && seconds(last_seen_ns_, in.now_ns) > p_.lost_s;
  switch (state_) {
    case GraspState::kWait:
      if (in.target_valid) {
        state_ = GraspState::kApproach;
        first_seen_ns_ = entered_ns_ = in.now_ns;
      }
      break;
    case GraspState::kApproach:
      if (lost) {
        fail("target lost");
      } else if (since_seen(in.now_ns) > p_.timeout_s) {
        fail("timeout");
      } else if (in.target_valid && in.may_close &&
                 in.error_px < (in.on_target_px > 0.0 ? in.on_target_px : p_.on_target_px) &&
                 in.relative_speed < p_.relative_speed_px_s) {
        state_ = GraspState::kClose;
        entered_ns_ = in.now_ns;
        gap_moving_ = false;
      }
      break;
    case GraspState::kClose:
      if (lost) {
        fail("target lost");
      } else if (in.grip_opening < p_.min_hold_gap) {
        fail("closed on nothing");
      } else if (seconds(entered_ns_, in.now_ns) > p_.close_time_s) {
        fail("tips did not close");
      } else if (gap_speed < -p_.settle_speed) {
        // The tips are moving: only a stop after this counts as closed, so the actuator's
        // lag before it starts moving is not mistaken for closed tips.
        gap_moving_ = true;
      } else if (gap_moving_ && std::abs(gap_speed) < p_.settle_speed) {
        state_ = GraspState::kVerify;
        entered_ns_ = in.now_ns;
      }
      break;
    case GraspState::kVerify:
      if (lost) {
        fail("target lost");
      } else if (in.grip_opening < p_.min_hold_gap) {
        fail("closed on nothing");
      } else if (in.target_valid && in.error_px > p_.hold_px) {
        fail("target slipped");
      } else if (seconds(entered_ns_, in.now_ns) >= p_.verify_time_s) {
        state_ = GraspState::kDone;
        entered_ns_ = in.now_ns;
      }
      break;
    case GraspState::kDone:
    case GraspState::kFailed:
      break;
  }
  return state_;
}

}  // namespace tweezers::servo
