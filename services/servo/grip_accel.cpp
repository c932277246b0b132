#include "services/servo/grip_accel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tweezers::servo {

namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// Pitch of the tool's long axis about the grip axis, as the sim's dynamics measure it.
double pitch_of(const Eigen::Isometry3d& pose) noexcept {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(-x.z(), x.x());
}

}  // namespace

GripAccelLimiter::GripAccelLimiter(const model::RobotModel& robot, model::LinkIndex tool_link,
                                   const model::ToolInertia& tool, const model::GripModel& grip,
                                   double fraction) noexcept
    : robot_(robot),
      tool_link_(tool_link),
      tool_(tool),
      grip_(grip),
      fraction_(fraction),
      probe_(Eigen::VectorXd::Zero(robot.num_actuated())) {}

double GripAccelLimiter::scale(model::KinematicsWorkspace& ws,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const model::PassiveState& passive,
                               const Eigen::Ref<const Eigen::VectorXd>& previous,
                               const Eigen::Ref<const Eigen::VectorXd>& qdot, double dt,
                               double grip_force) noexcept {
  // Directional derivative along the change: one extra pose instead of a full Jacobian.
  constexpr double kStep = 1e-6;
  probe_ = q + kStep * (qdot - previous);
  const Eigen::Isometry3d pose = model::link_pose(robot_, ws, q, passive, tool_link_);
  const Eigen::Isometry3d moved = model::link_pose(robot_, ws, probe_, passive, tool_link_);
  const Eigen::Vector3d accel = (moved.translation() - pose.translation()) / (kStep * dt);
  double dpitch = pitch_of(moved) - pitch_of(pose);
  if (dpitch > std::numbers::pi) dpitch -= 2.0 * std::numbers::pi;
  if (dpitch < -std::numbers::pi) dpitch += 2.0 * std::numbers::pi;
  const double alpha = dpitch / (kStep * dt);

  const Eigen::Vector3d axis = pose.linear().col(1);
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const model::ToolLoad still =
      model::passive_joint_load(tool_, pose, axis, none, 0.0, kGravity, none, pose.translation());
  const model::ToolLoad full = model::passive_joint_load(tool_, pose, axis, accel, alpha, kGravity,
                                                         none, pose.translation());
  const model::GripAnalysis held = model::analyze_grip(grip_, grip_force, still);
  if (!held.valid) return 1.0;
  const double limit = fraction_ * held.max_moment;
  const double m0 = still.signed_moment;
  const double m1 = full.signed_moment - m0;
  if (std::abs(m0) >= limit) return 1.0;
  if (std::abs(m0 + m1) <= limit) return 1.0;
  const double bound = m1 > 0.0 ? limit : -limit;
  return std::clamp((bound - m0) / m1, 0.0, 1.0);
}

}  // namespace tweezers::servo
