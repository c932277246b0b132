#pragma once
// One feature's track over frames: its Kalman filter, the NIS gate, and when to restart.
// A measurement inside the gate is fused; one outside it is not published (the feature
// is invalid in that frame) and, when jump_frames of them come in a row, the track
// restarts at the last with the velocity between the last two. A track that goes
// coast_frames without any measurement is lost; the next measurement starts it again.
// Every start after the first is counted: restarts happen on a loss or a jump only,
// never because the motion was fast (a re-acquired feature is gated like a tracked one).
#include <cstdint>

#include "services/tracker/config.hpp"
#include "services/tracker/filter.hpp"

namespace tweezers::tracker {

struct FeatureEstimate;

class FeatureTrack {
 public:
  FeatureTrack(const FilterConfig& config, double jerk_px_s3, double min_sd_px) noexcept;

  // Forgets the track and its counters (a new trial).
  void reset() noexcept;
  bool started() const noexcept { return filter_.started(); }
  // Position predicted at stamp_ns and its standard deviation per axis.
  void predict(std::uint64_t stamp_ns, double& x, double& y, double& sd) const noexcept {
    filter_.predict(stamp_ns, x, y, sd);
  }
  void predict_velocity(std::uint64_t stamp_ns, double& vx, double& vy) const noexcept {
    filter_.predict_velocity(stamp_ns, vx, vy);
  }
  // A measurement in this frame (sd: its own standard deviation per axis, floored at the
  // configured minimum); true when it was accepted.
  bool measured(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept;
  // No measurement in this frame.
  void missed() noexcept;
  // Fills u, v, du, dv, sd_px: the estimate at stamp_ns + offset_s (nothing before any).
  void publish(std::uint64_t stamp_ns, double offset_s, FeatureEstimate& e) const noexcept;
  std::uint64_t restarts() const noexcept { return restarts_; }
  double min_sd() const noexcept { return min_sd_; }

 private:
  void restart(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept;

  FilterConfig c_;
  double min_sd_;
  KalmanCa2d filter_;
  bool ever_started_ = false;
  int rejected_ = 0;  // consecutive measurements outside the gate
  int coasted_ = 0;   // consecutive frames without an accepted measurement
  double rejected_x_ = 0.0, rejected_y_ = 0.0;
  std::uint64_t rejected_ns_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace tweezers::tracker
