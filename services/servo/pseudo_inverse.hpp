#pragma once
// Joint-speed-weighted, damped pseudo-inverse of a 1- or 2-row image Jacobian.
//
// Joints are scaled by their speed limits (qdot = W s, W = diag(w)), so the least-norm
// solution spends each joint's motion in proportion to what it can do: the slider's
// 2 m/s and a finger's 30 rad/s share the task instead of the "cheapest" joint taking
// all of it. A weight of 0 removes a joint from the task. Near a singularity (smallest
// singular value sigma of J W below epsilon) damping lambda^2 = lambda_max^2
// (1 - (sigma/epsilon)^2) is added (Nakamura and Hanafusa's damped least squares), so
// the command stays bounded; the damping and sigma are reported.
#include "services/servo/types.hpp"

namespace tweezers::servo {

struct PinvParams {
  double epsilon = 0.0;     // sigma below which damping starts [px/s per unit scaled speed]
  double lambda_max = 0.0;  // damping at sigma = 0
};

struct PinvReport {
  double min_singular_value = 0.0;
  double damping = 0.0;   // lambda (not squared); 0 = undamped
  bool singular = false;  // sigma < epsilon
};

// Workspace for one solve; keeps the pseudo-inverse of J W for the null-space term.
struct PinvWorkspace {
  TaskMat a;            // J W
  JointTaskMat a_pinv;  // (J W)^+
};

// Fills ws.a and ws.a_pinv from J (m x n, m in {1, 2}) and weights w (n).
PinvReport weighted_damped_pinv(const TaskMat& j, const JointVec& w, const PinvParams& p,
                                PinvWorkspace& ws) noexcept;

// qdot = W ( A^+ xidot + (I - A^+ A) W^-1 qdot_null ): the task velocity plus a
// secondary joint motion projected so it does not disturb the image task. Joints with
// weight 0 get 0.
void resolve(const PinvWorkspace& ws, const JointVec& w, const TaskVec& xidot,
             const JointVec& qdot_null, JointVec& qdot) noexcept;

}  // namespace tweezers::servo
