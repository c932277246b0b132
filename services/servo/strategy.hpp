#pragma once
// Which of the paper's three cases this trial is (Sec. III-B) and the phase within it.
//
// Chosen by configuration, or detected from the target's first frames: a grain that
// rises in the image (v decreasing: v grows downward) is the upward case, one that
// falls is the downward case, one whose vertical image speed stays small is sliding on
// the table if it is on the table's row, and else falling from rest (downward): nothing
// holds a slow grain up in the air, so it is about to accelerate down. The upward case has two
// phases: phase I servoes u only while the grain is fast; phase II (u and v) starts once its image
// speed falls below a threshold, and stays (no switching back and forth on a noisy speed).
//
// Both decisions read the image speed from the target's positions over the last
// detect_frames frames (exposure stamps), not from the tracker's velocity. The tracker's
// filter once restarted at zero velocity while the grain entered the view; it now takes
// the velocity from a track's first two measurements, so both read the same motion from
// the second frame on, but a track's first frame still reports velocity 0, and positions
// keep the decision independent of the filter's tuning.
#include <array>
#include <cstdint>

#include "services/servo/types.hpp"

namespace tweezers::servo {

struct StrategyParams {
  Strategy fixed = Strategy::kNone;  // kNone: detect
  int detect_frames = 1;             // valid target frames the speed is measured over (<= 100)
  double vertical_speed = 0.0;       // [px/s]: |mean dv| above this is flight
  double phase2_speed = 0.0;         // [px/s]: upward phase I -> II below this
  // Image row above which (v smaller) a grain is clear of the table: one that is slow
  // there is not sliding on the table but about to fall (released from rest in view).
  // <= 0: every slow grain is the plane case.
  double air_row_px = 0.0;
};

class StrategyLogic {
 public:
  explicit StrategyLogic(StrategyParams p) noexcept : p_(p) { reset(); }
  void reset() noexcept;

  // Feeds one frame's target, exposed at stamp_ns; returns the strategy (kNone while
  // still detecting).
  Strategy update(const ImagePoint& target, std::uint64_t stamp_ns) noexcept;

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
  struct Sample {
    double u = 0.0, v = 0.0;
    std::uint64_t ns = 0;
  };
  std::array<Sample, 101> ring_{};  // the last detect_frames + 1 valid frames
};

}  // namespace tweezers::servo
