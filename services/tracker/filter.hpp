#pragma once
// A constant-acceleration Kalman filter per image point (state u, du, ddu and v, dv, ddv;
// white jerk as the process noise; both axes share one covariance since their noise is
// the same). Each measurement brings its own standard deviation (from its fit's
// residuals). An innovation whose normalised square (NIS, chi-square with 2 degrees of
// freedom) exceeds the gate is not fused: the caller decides whether the track jumped.
// Stamps come from the frames, so an irregular frame rate gives the right velocity.
// Everything is noexcept and fixed-size.
#include <array>
#include <cstdint>

#include "services/tracker/config.hpp"

namespace tweezers::tracker {

class KalmanCa2d {
 public:
  // jerk_px_s3: the rms jerk the motion is expected to have (sets the process noise).
  KalmanCa2d(const FilterConfig& config, double jerk_px_s3) noexcept;

  void reset() noexcept { started_ = false; }
  bool started() const noexcept { return started_; }

  // Starts a track at a measurement; with a previous one (px, py at prev_ns), the velocity
  // is their difference instead of unknown.
  void start(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept;
  void start_from_two(std::uint64_t prev_ns, double px, double py, std::uint64_t stamp_ns,
                      double mx, double my, double sd) noexcept;

  // Position predicted at stamp_ns and its standard deviation per axis (process only).
  void predict(std::uint64_t stamp_ns, double& x, double& y, double& sd) const noexcept;
  // Velocity predicted at stamp_ns [px/s] (0 before any measurement).
  void predict_velocity(std::uint64_t stamp_ns, double& vx, double& vy) const noexcept;
  // The NIS of a measurement at stamp_ns against the prediction.
  double nis(std::uint64_t stamp_ns, double mx, double my, double sd) const noexcept;
  // Fuses a measurement (after gating); returns its NIS.
  double update(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept;

  // The estimate at the last update's stamp plus offset_s (>= 0 or not), and its 1-sigma.
  void ahead(double offset_s, double& x, double& y, double& vx, double& vy,
             double& sd) const noexcept;
  std::uint64_t stamp_ns() const noexcept { return stamp_ns_; }

 private:
  using Mat = std::array<std::array<double, 3>, 3>;
  double dt_since(std::uint64_t stamp_ns) const noexcept;
  Mat predicted_cov(double dt) const noexcept;

  FilterConfig c_;
  double q_;  // white-jerk spectral density [px^2 / s^5]
  bool started_ = false;
  std::uint64_t stamp_ns_ = 0;
  std::array<double, 3> x_{}, y_{};  // position, velocity, acceleration
  Mat p_{};
};

}  // namespace tweezers::tracker
