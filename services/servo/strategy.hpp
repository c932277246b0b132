#pragma once
// Which of the paper's three cases this trial is (Sec. III-B) and the phase within it.
//
// Chosen by configuration, or detected from the target's first frames: a grain that
// rises in the image (v decreasing: v grows downward) is the upward case, one that
// falls is the downward case, one whose vertical image speed stays small is sliding on
// the table. The upward case has two phases: phase I servoes u only while the grain is
// fast; phase II (u and v) starts once its image speed falls below a threshold, and
// stays (no switching back and forth on a noisy speed).
#include "services/servo/types.hpp"

namespace tweezers::servo {

struct StrategyParams {
  Strategy fixed = Strategy::kNone;  // kNone: detect
  int detect_frames = 1;             // valid target frames averaged before deciding
  double vertical_speed = 0.0;       // [px/s]: |mean dv| above this is flight
  double phase2_speed = 0.0;         // [px/s]: upward phase I -> II below this
};

class StrategyLogic {
 public:
  explicit StrategyLogic(StrategyParams p) noexcept : p_(p) { reset(); }
  void reset() noexcept;

  // Feeds one frame's target; returns the strategy (kNone while still detecting).
  Strategy update(const ImagePoint& target) noexcept;

  Strategy strategy() const noexcept { return strategy_; }
  int phase() const noexcept { return phase_; }
  // Image rows servoed in this phase: u only in upward phase I.
  bool servo_v() const noexcept { return !(strategy_ == Strategy::kUpward && phase_ == 1); }
  // Whether the grasp may close in this phase.
  bool may_close() const noexcept { return strategy_ != Strategy::kNone && servo_v(); }

 private:
  StrategyParams p_;
  Strategy strategy_ = Strategy::kNone;
  int phase_ = 1;
  int seen_ = 0;
  double sum_dv_ = 0.0;
};

}  // namespace tweezers::servo
