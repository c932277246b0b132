#pragma once
// The image Jacobian of Eq. 7, J = (df/dx)(dg/dq), and the pseudo-inverse of Eq. 8. Both
// allocate nothing and never throw, for the servo's per-frame step.
#include <Eigen/Core>

#include "model/camera.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"

namespace tweezers::model {

// J (2 x num_actuated) of the image point of `link` (the tweezers tip); writes its (u, v)
// to *uv when given. False when sizes are wrong or the point cannot be projected.
bool image_jacobian(const Camera& camera, const RobotModel& model, KinematicsWorkspace& ws,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                    LinkIndex link, Eigen::Ref<Eigen::Matrix2Xd> jacobian,
                    Eigen::Vector2d* uv = nullptr) noexcept;

// Damped right pseudo-inverse of a 2 x N Jacobian: J^T (J J^T + damping^2 I)^-1 (N x 2).
// damping = 0 gives the Moore-Penrose inverse of a full-rank J. Scaling the columns by
// per-joint weights before the call is how the servo favours some joints over others.
// False when sizes are wrong, damping < 0, or J J^T + damping^2 I is singular.
bool damped_pseudo_inverse(const Eigen::Ref<const Eigen::Matrix2Xd>& jacobian, double damping,
                           Eigen::Ref<Eigen::MatrixX2d> inverse) noexcept;

}  // namespace tweezers::model
