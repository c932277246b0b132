#pragma once
// Exposure stamps for lockstep frames. The tracker's velocities and the servo's grasp
// timing (200 ms from first sight) divide by stamp differences, so the stamps must
// advance by the simulated frame period; stamping the wall clock at publish made them
// advance by however long the pipeline took (~1.4 ms for a 2 ms frame), which scaled
// every image velocity by ~1.4 and shortened every servo timeout. The stamps stay on
// the monotonic clock, near real time, so the freshness checks still hold: the node
// waits until a frame's stamp has come, and when the pipeline falls behind by more than
// max_lag the grid is moved up (one irregular interval instead of stale features).
// Plain data and caller-given clock.
#include <cstdint>

namespace tweezers::sim {

class FrameClock {
 public:
  explicit FrameClock(std::uint64_t max_lag_ns) noexcept : max_lag_ns_(max_lag_ns) {}

  // A trial starts at now_ns: frame time 0 is stamped now.
  void start(std::uint64_t now_ns) noexcept { base_ns_ = now_ns; }

  // The stamp of the frame at simulated time frame_ns (since the trial's start), given
  // the time now. The caller waits until the stamp before publishing (wait_ns).
  std::uint64_t stamp(std::uint64_t frame_ns, std::uint64_t now_ns) noexcept;
  // How long to wait at now_ns for the stamp to come (0 when it has).
  static std::uint64_t wait_ns(std::uint64_t stamp_ns, std::uint64_t now_ns) noexcept {
    return stamp_ns > now_ns ? stamp_ns - now_ns : 0;
  }
  std::uint64_t rebases() const noexcept { return rebases_; }

 private:
  std::uint64_t max_lag_ns_;
  std::uint64_t base_ns_ = 0;
  std::uint64_t rebases_ = 0;
};

}  // namespace tweezers::sim
