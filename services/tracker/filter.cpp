#include "services/tracker/filter.hpp"

#include <cmath>

namespace tweezers::tracker {
namespace {

using Vec = std::array<double, 3>;

// x <- F(dt) x for a constant-acceleration state.
Vec propagate(const Vec& s, double dt) noexcept {
  return {s[0] + dt * s[1] + 0.5 * dt * dt * s[2], s[1] + dt * s[2], s[2]};
}

}  // namespace

KalmanCa2d::KalmanCa2d(const FilterConfig& config, double jerk_px_s3) noexcept
    : c_(config), q_(jerk_px_s3 * jerk_px_s3 * config.nominal_dt_s) {}

double KalmanCa2d::dt_since(std::uint64_t stamp_ns) const noexcept {
  if (stamp_ns <= stamp_ns_) return c_.nominal_dt_s;
  return static_cast<double>(stamp_ns - stamp_ns_) * 1e-9;
}

KalmanCa2d::Mat KalmanCa2d::predicted_cov(double dt) const noexcept {
  // F P F' + Q(dt), Q of white jerk with spectral density q_.
  const Mat f = {{{1.0, dt, 0.5 * dt * dt}, {0.0, 1.0, dt}, {0.0, 0.0, 1.0}}};
  Mat fp{}, out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) fp[i][j] += f[i][k] * p_[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) out[i][j] += fp[i][k] * f[j][k];
  const double t2 = dt * dt, t3 = t2 * dt, t4 = t3 * dt, t5 = t4 * dt;
  const Mat q = {
      {{t5 / 20.0, t4 / 8.0, t3 / 6.0}, {t4 / 8.0, t3 / 3.0, t2 / 2.0}, {t3 / 6.0, t2 / 2.0, dt}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] += q_ * q[i][j];
  return out;
}

void KalmanCa2d::start(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept {
  x_ = {mx, 0.0, 0.0};
  y_ = {my, 0.0, 0.0};
  // Velocity and acceleration unknown up to the fastest motion the tracker follows: the
  // next measurement sets the velocity (a difference of two positions), the one after
  // the acceleration.
  p_ = {};
  p_[0][0] = sd * sd;
  p_[1][1] = c_.max_speed_px_s * c_.max_speed_px_s;
  p_[2][2] = c_.max_accel_px_s2 * c_.max_accel_px_s2;
  stamp_ns_ = stamp_ns;
  started_ = true;
}

void KalmanCa2d::start_from_two(std::uint64_t prev_ns, double px, double py, std::uint64_t stamp_ns,
                                double mx, double my, double sd) noexcept {
  start(stamp_ns, mx, my, sd);
  if (stamp_ns <= prev_ns) return;
  const double dt = static_cast<double>(stamp_ns - prev_ns) * 1e-9;
  x_[1] = (mx - px) / dt;
  y_[1] = (my - py) / dt;
  // Two positions of variance sd^2: their difference over dt, and the cross term.
  p_[1][1] = 2.0 * sd * sd / (dt * dt) + c_.max_accel_px_s2 * c_.max_accel_px_s2 * dt * dt * 0.25;
  p_[0][1] = p_[1][0] = sd * sd / dt;
}

void KalmanCa2d::predict(std::uint64_t stamp_ns, double& x, double& y, double& sd) const noexcept {
  const double dt = started_ ? dt_since(stamp_ns) : 0.0;
  x = propagate(x_, dt)[0];
  y = propagate(y_, dt)[0];
  sd = started_ ? std::sqrt(predicted_cov(dt)[0][0]) : 0.0;
}

void KalmanCa2d::predict_velocity(std::uint64_t stamp_ns, double& vx, double& vy) const noexcept {
  const double dt = started_ ? dt_since(stamp_ns) : 0.0;
  vx = started_ ? propagate(x_, dt)[1] : 0.0;
  vy = started_ ? propagate(y_, dt)[1] : 0.0;
}

double KalmanCa2d::nis(std::uint64_t stamp_ns, double mx, double my, double sd) const noexcept {
  if (!started_) return 0.0;
  const double dt = dt_since(stamp_ns);
  const double s = predicted_cov(dt)[0][0] + sd * sd;
  const double rx = mx - propagate(x_, dt)[0];
  const double ry = my - propagate(y_, dt)[0];
  return (rx * rx + ry * ry) / s;
}

double KalmanCa2d::update(std::uint64_t stamp_ns, double mx, double my, double sd) noexcept {
  if (!started_) {
    start(stamp_ns, mx, my, sd);
    return 0.0;
  }
  const double dt = dt_since(stamp_ns);
  const Mat p = predicted_cov(dt);
  x_ = propagate(x_, dt);
  y_ = propagate(y_, dt);
  const double s = p[0][0] + sd * sd;
  const Vec k = {p[0][0] / s, p[1][0] / s, p[2][0] / s};
  const double rx = mx - x_[0];
  const double ry = my - y_[0];
  for (int i = 0; i < 3; ++i) {
    x_[static_cast<std::size_t>(i)] += k[static_cast<std::size_t>(i)] * rx;
    y_[static_cast<std::size_t>(i)] += k[static_cast<std::size_t>(i)] * ry;
  }
  // Joseph's form is not needed at this size: (I - K H) P keeps P symmetric when P is.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p_[i][j] = p[i][j] - k[static_cast<std::size_t>(i)] * p[0][j];
  stamp_ns_ = stamp_ns;
  return (rx * rx + ry * ry) / s;
}

void KalmanCa2d::ahead(double offset_s, double& x, double& y, double& vx, double& vy,
                       double& sd) const noexcept {
  const Vec a = propagate(x_, offset_s);
  const Vec b = propagate(y_, offset_s);
  x = a[0];
  y = b[0];
  vx = a[1];
  vy = b[1];
  if (offset_s > 0.0) {
    // Ahead of the last measurement: the motion to come adds its process noise.
    sd = std::sqrt(predicted_cov(offset_s)[0][0]);
    return;
  }
  // Back from it (to the exposure's start): F(t) P F(t)' alone.
  const double t = offset_s;
  const double f0 = 1.0, f1 = t, f2 = 0.5 * t * t;
  const double var = f0 * (f0 * p_[0][0] + f1 * p_[0][1] + f2 * p_[0][2]) +
                     f1 * (f0 * p_[1][0] + f1 * p_[1][1] + f2 * p_[1][2]) +
                     f2 * (f0 * p_[2][0] + f1 * p_[2][1] + f2 * p_[2][2]);
  // With a very large process noise the terms cancel to rounding error: the last
  // update's own variance then stands in (the shift is a fraction of a frame).
  sd = std::sqrt(var > 0.25 * p_[0][0] ? var : p_[0][0]);
}

}  // namespace tweezers::tracker
