#pragma once
// The secondary task resolved in the Jacobian's null space: pull the task joints toward
// the grip posture and push them off their limits. Expressed as a joint velocity; the
// caller projects it (resolve()) so it never moves the tip in the image.
#include "services/servo/types.hpp"

namespace tweezers::servo {

struct NullSpaceParams {
  double posture_gain = 0.0;  // [1/s]: qdot = gain * (q_rest - q)
  double limit_gain = 0.0;    // [1/s]: extra push inside the margin
  double limit_margin = 0.0;  // fraction of the joint's range where the push starts
};

struct JointLimits {
  JointVec lower;  // [rad or m]
  JointVec upper;
  JointVec speed;  // [rad/s or m/s], > 0
};

// qdot_null(i) = g_p (rest_i - q_i) + g_l * margin push, for joints with active(i) > 0;
// 0 elsewhere. The push grows linearly from 0 at the margin to g_l * margin * range at
// the limit, directed inward.
void null_space_motion(const JointVec& q, const JointVec& rest, const JointLimits& limits,
                       const JointVec& active, const NullSpaceParams& p,
                       JointVec& qdot_null) noexcept;

}  // namespace tweezers::servo
