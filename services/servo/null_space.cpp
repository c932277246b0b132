#include "services/servo/null_space.hpp"

namespace tweezers::servo {

void null_space_motion(const JointVec& q, const JointVec& rest, const JointLimits& limits,
                       const JointVec& active, const NullSpaceParams& p,
                       JointVec& qdot_null) noexcept {
  const Eigen::Index n = q.size();
  qdot_null.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (active(i) <= 0.0) {
      qdot_null(i) = 0.0;
      continue;
    }
    const double range = limits.upper(i) - limits.lower(i);
    const double band = p.limit_margin * range;
    double push = 0.0;
    const double to_lower = q(i) - limits.lower(i);
    const double to_upper = limits.upper(i) - q(i);
    if (band > 0.0 && to_lower < band) push += (band - to_lower);
    if (band > 0.0 && to_upper < band) push -= (band - to_upper);
    qdot_null(i) = p.posture_gain * (rest(i) - q(i)) + p.limit_gain * push;
  }
}

}  // namespace tweezers::servo
