#pragma once
// Joint velocity and acceleration limits that keep the direction of motion.
//
// Clipping joints one by one bends the tip's path (the slider saturates, the fingers do
// not, the tip drifts sideways). Instead the whole vector is scaled: first the desired
// velocity by the largest c <= 1 that keeps every joint under its speed limit, then the
// change from the previous command by the largest beta <= 1 that keeps every joint
// under its acceleration limit. The result is a convex combination of two in-limit
// vectors, so it is in limits too.
#include "services/servo/types.hpp"

namespace tweezers::servo {

struct SaturationReport {
  double velocity_scale = 1.0;  // c
  double accel_scale = 1.0;     // beta
  bool saturated() const noexcept { return velocity_scale < 1.0 || accel_scale < 1.0; }
};

// qdot is replaced by the limited command. speed and accel are > 0 per joint.
SaturationReport saturate(JointVec& qdot, const JointVec& previous, const JointVec& speed,
                          const JointVec& accel, double dt) noexcept;

}  // namespace tweezers::servo
