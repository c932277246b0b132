#pragma once
// An alpha-beta filter per image point: smooths the measured position, estimates the
// image velocity, and predicts across the pipeline's latency. Stamps come from the
// frames, so an irregular frame rate gives the right velocity.
#include <cmath>
#include <cstdint>

#include "services/tracker/config.hpp"

namespace tweezers::tracker {

class AlphaBeta2d {
 public:
  explicit AlphaBeta2d(const FilterConfig& config) : c_(config) {}

  void reset() noexcept { started_ = false; }
  bool started() const noexcept { return started_; }

  // Position predicted at stamp_ns from the last update (the last estimate before any).
  void predict(std::uint64_t stamp_ns, double& x, double& y) const noexcept {
    const double dt = started_ ? dt_since(stamp_ns) : 0.0;
    x = x_ + vx_ * dt;
    y = y_ + vy_ * dt;
  }

  void update(std::uint64_t stamp_ns, double mx, double my) noexcept {
    if (!started_) {
      start(stamp_ns, mx, my);
      return;
    }
    const double dt = dt_since(stamp_ns);
    const double px = x_ + vx_ * dt;
    const double py = y_ + vy_ * dt;
    const double rx = mx - px;
    const double ry = my - py;
    // A jump the filter cannot have produced (re-acquired elsewhere): start over rather
    // than drag a stale velocity into the new track.
    if (std::hypot(rx, ry) > c_.gate_px) {
      start(stamp_ns, mx, my);
      return;
    }
    x_ = px + c_.alpha * rx;
    y_ = py + c_.alpha * ry;
    vx_ += c_.beta / dt * rx;
    vy_ += c_.beta / dt * ry;
    stamp_ns_ = stamp_ns;
  }

  double x() const noexcept { return x_; }
  double y() const noexcept { return y_; }
  double vx() const noexcept { return vx_; }  // px/s
  double vy() const noexcept { return vy_; }
  // The estimate extrapolated by the configured latency (plus offset_s).
  double x_ahead(double offset_s = 0.0) const noexcept {
    return x_ + vx_ * (c_.predict_s + offset_s);
  }
  double y_ahead(double offset_s = 0.0) const noexcept {
    return y_ + vy_ * (c_.predict_s + offset_s);
  }

 private:
  void start(std::uint64_t stamp_ns, double mx, double my) noexcept {
    x_ = mx;
    y_ = my;
    vx_ = vy_ = 0.0;
    stamp_ns_ = stamp_ns;
    started_ = true;
  }
  double dt_since(std::uint64_t stamp_ns) const noexcept {
    if (stamp_ns <= stamp_ns_) return c_.nominal_dt_s;
    return static_cast<double>(stamp_ns - stamp_ns_) * 1e-9;
  }

  FilterConfig c_;
  bool started_ = false;
  std::uint64_t stamp_ns_ = 0;
  double x_ = 0, y_ = 0, vx_ = 0, vy_ = 0;
};

}  // namespace tweezers::tracker
