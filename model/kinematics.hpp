#pragma once
// Forward kinematics and position Jacobians on a RobotModel (the x = g(q) of Sec. III-B and
// its dg/dq). A KinematicsWorkspace is allocated once per model; every call below then
// allocates nothing and never throws, so the servo and the sim may call them per cycle.
//
// Preconditions of the per-cycle calls: q.size() == model.num_actuated(), link a valid
// index. When they do not hold, poses come back as NaN and the bool calls return false,
// so a bad call shows up instead of moving the robot somewhere plausible.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/robot_model.hpp"

namespace tweezers::model {

class KinematicsWorkspace {
 public:
  explicit KinematicsWorkspace(const RobotModel& model);

  // World pose of each link after update_all_poses() (or of the links on the chain of
  // the last link_pose()/position_jacobian() call).
  const Eigen::Isometry3d& pose(LinkIndex link) const {
    return poses_[static_cast<std::size_t>(link)];
  }
  // The model it was made for has this many links (a workspace fits one model).
  int num_links() const { return static_cast<int>(poses_.size()); }
  // A preallocated 3 x num_actuated buffer for algorithms built on position_jacobian
  // (image_jacobian); its contents are unspecified between calls.
  Eigen::Matrix3Xd& scratch_jacobian() { return scratch_jacobian_; }

 private:
  friend struct KinematicsAccess;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<LinkIndex> chain_;  // scratch: root..link path
  Eigen::Matrix3Xd scratch_jacobian_;
};

// World pose of every link (for rendering and dynamics).
bool update_all_poses(const RobotModel& model, KinematicsWorkspace& ws,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const PassiveState& passive) noexcept;

// World pose of one link (only its chain is computed).
Eigen::Isometry3d link_pose(const RobotModel& model, KinematicsWorkspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                            LinkIndex link) noexcept;

Eigen::Vector3d link_position(const RobotModel& model, KinematicsWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const PassiveState& passive, LinkIndex link) noexcept;

// d(position of link origin, world)/dq over the actuated joints: 3 x num_actuated();
// joints off the link's chain give zero columns. Writes the link's world position to
// *position when given.
bool position_jacobian(const RobotModel& model, KinematicsWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                       LinkIndex link, Eigen::Ref<Eigen::Matrix3Xd> jacobian,
                       Eigen::Vector3d* position = nullptr) noexcept;

// d(position of link origin, world)/d(grip_angle, jaw_opening): 3 x 2, for the sim's
// passive-joint dynamics and the servo's prediction of the swing in point contact.
bool passive_jacobian(const RobotModel& model, KinematicsWorkspace& ws,
                      const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                      LinkIndex link, Eigen::Ref<Eigen::Matrix<double, 3, 2>> jacobian) noexcept;

}  // namespace tweezers::model
