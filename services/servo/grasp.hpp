#pragma once
// The grasp as a state machine: wait -> approach -> close -> verify -> done, or failed.
//
//   wait      no target seen yet this trial
//   approach  servoing; closes once the tip is on the grain (image error under a
//             tolerance), their relative image speed is low and the strategy allows it
//             (not in upward phase I). The paper's rule: closing must start within
//             timeout (200 ms) of the grain first being seen, else failed "timeout".
//   close     tips closing (JointCommand.close); done closing when the tip gap stops
//             shrinking. A gap under the grain's size means the tips met nothing.
//   verify    tips closed; the grain must stay on the tip for verify time.
//   done      held. failed: gives up (opens, holds), with a reason.
// Losing the target for longer than lost time fails the grasp in any active state.
#include <cstdint>

#include "services/servo/types.hpp"

namespace tweezers::servo {

struct GraspParams {
  double timeout_s = 0.0;
  double lost_s = 0.0;
  double on_target_px = 0.0;
  double relative_speed_px_s = 0.0;
  double close_time_s = 0.0;  // longest allowed time for the tips to close
  double settle_speed = 0.0;  // [m/s]: gap speed under which the tips have closed
  double min_hold_gap = 0.0;  // [m]: a closed gap under this held nothing
  double verify_time_s = 0.0;
  double hold_px = 0.0;  // image error allowed while verifying
};

struct GraspInput {
  std::uint64_t now_ns = 0;
  bool target_valid = false;
  double error_px = 0.0;        // |xi_d - xi|
  double on_target_px = 0.0;    // > 0: closing tolerance for this frame instead of the configured
  double relative_speed = 0.0;  // |xidot_target - xidot_tip| [px/s]
  bool may_close = false;
  double grip_opening = 0.0;  // [m]
};

class GraspMachine {
 public:
  explicit GraspMachine(GraspParams p) noexcept : p_(p) {}
  void reset() noexcept;
  GraspState update(const GraspInput& in) noexcept;

  GraspState state() const noexcept { return state_; }
  const char* reason() const noexcept { return reason_; }
  bool closing() const noexcept {
    return state_ == GraspState::kClose || state_ == GraspState::kVerify ||
           state_ == GraspState::kDone;
  }
  // Seconds since the target was first seen (0 before).
  double since_seen(std::uint64_t now_ns) const noexcept;

 private:
  void fail(const char* why) noexcept;
  GraspParams p_;
  GraspState state_ = GraspState::kWait;
  const char* reason_ = "";
  std::uint64_t first_seen_ns_ = 0;
  std::uint64_t last_seen_ns_ = 0;
  std::uint64_t entered_ns_ = 0;
  std::uint64_t last_ns_ = 0;
  double last_gap_ = 0.0;
  bool gap_moving_ = false;
};

}  // namespace tweezers::servo
