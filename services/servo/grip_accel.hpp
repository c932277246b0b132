#pragma once
// Keeps the hand's acceleration within what soft-finger contact holds at the commanded
// grip force (Sec. II, Table I): the passive joint turns once the moment about the grip
// axis exceeds mu_rs F_n, and the tool then swings while the image Jacobian assumes it
// rigid. The moment is affine in the commanded change of joint velocity (the grip
// point's linear and the tool's angular acceleration both are, Newton-Euler in
// model::passive_joint_load), so the largest fraction of the change that keeps |M_n|
// under a share of the held moment has a closed form.
#include <Eigen/Core>

#include "model/grip.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"

namespace tweezers::servo {

class GripAccelLimiter {
 public:
  // `fraction` of the held moment mu_rs F_n may be used (the rest covers the actuators'
  // transients and the velocity terms the load model neglects).
  GripAccelLimiter(const model::RobotModel& robot, model::LinkIndex tool_link,
                   const model::ToolInertia& tool, const model::GripModel& grip,
                   double fraction) noexcept;

  // Fraction beta in [0, 1] of the velocity change (qdot - previous) over dt that keeps
  // soft-finger contact at grip_force in pose (q, passive). 1 when gravity alone already
  // turns the tool (nothing the hand's motion can save) or when the change helps.
  double scale(model::KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
               const model::PassiveState& passive,
               const Eigen::Ref<const Eigen::VectorXd>& previous,
               const Eigen::Ref<const Eigen::VectorXd>& qdot, double dt,
               double grip_force) noexcept;

 private:
  const model::RobotModel& robot_;
  model::LinkIndex tool_link_;
  model::ToolInertia tool_;
  model::GripModel grip_;
  double fraction_;
  Eigen::VectorXd probe_;
};

}  // namespace tweezers::servo
