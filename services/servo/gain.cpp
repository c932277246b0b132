#include "services/servo/gain.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::servo {

double eq10_gain(double k, double rate, const Eq10Params& p) noexcept {
  return std::clamp(k + p.a * (p.b - rate), p.k_min, p.k_max);
}

void ImageRateEstimator::reset() noexcept {
  has_ref_ = false;
  has_rate_ = false;
  rate_ = 0.0;
}

double ImageRateEstimator::update(double u, double v, double x, double y, double z) noexcept {
  if (!has_ref_) {
    has_ref_ = true;
    ref_u_ = u, ref_v_ = v, ref_x_ = x, ref_y_ = y, ref_z_ = z;
    return rate_;
  }
  const double dx = std::sqrt((x - ref_x_) * (x - ref_x_) + (y - ref_y_) * (y - ref_y_) +
                              (z - ref_z_) * (z - ref_z_));
  // Waiting until the tip has moved enough keeps pixel noise from dominating the ratio;
  // the reference is only advanced when a sample is used.
  if (dx < p_.min_motion) return rate_;
  const double dxi = std::sqrt((u - ref_u_) * (u - ref_u_) + (v - ref_v_) * (v - ref_v_));
  const double sample = dxi / dx;
  rate_ = has_rate_ ? rate_ + p_.smoothing * (sample - rate_) : sample;
  has_rate_ = true;
  ref_u_ = u, ref_v_ = v, ref_x_ = x, ref_y_ = y, ref_z_ = z;
  return rate_;
}

double downward_gain(double initial_error, const DownwardGainParams& p) noexcept {
  if (initial_error <= p.tolerance) return p.k_min;
  return std::clamp(std::log(initial_error / p.tolerance) / p.time_left, p.k_min, p.k_max);
}

}  // namespace tweezers::servo
