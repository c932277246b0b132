#include "services/servo/saturation.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::servo {

SaturationReport saturate(JointVec& qdot, const JointVec& previous, const JointVec& speed,
                          const JointVec& accel, double dt) noexcept {
  SaturationReport r;
  const Eigen::Index n = qdot.size();
  double c = 1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double mag = std::abs(qdot(i));
    if (mag > speed(i)) c = std::min(c, speed(i) / mag);
  }
  qdot *= c;
  r.velocity_scale = c;

  double beta = 1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double change = std::abs(qdot(i) - previous(i));
    const double allowed = accel(i) * dt;
    if (change > allowed) beta = std::min(beta, allowed / change);
  }
  if (beta < 1.0) {
    for (Eigen::Index i = 0; i < n; ++i) qdot(i) = previous(i) + beta * (qdot(i) - previous(i));
  }
  r.accel_scale = beta;
  return r;
}

}  // namespace tweezers::servo
