#include "model/kinematics.hpp"

#include <limits>

namespace tweezers::model {

// The workspace's members are private so users cannot desynchronise them; the algorithms
// below reach them through this one door.
struct KinematicsAccess {
  static std::vector<Eigen::Isometry3d>& poses(KinematicsWorkspace& ws) { return ws.poses_; }
  static std::vector<LinkIndex>& chain(KinematicsWorkspace& ws) { return ws.chain_; }
};

KinematicsWorkspace::KinematicsWorkspace(const RobotModel& model)
    : poses_(static_cast<std::size_t>(model.num_links()), Eigen::Isometry3d::Identity()),
      scratch_jacobian_(3, model.num_actuated()) {
  chain_.reserve(static_cast<std::size_t>(model.num_links()));
}

namespace {

double joint_value(const Link& link, const Eigen::Ref<const Eigen::VectorXd>& q,
                   const PassiveState& passive) noexcept {
  if (link.actuated_index >= 0) return q[link.actuated_index];
  if (link.passive_index >= 0) {
    const double source =
        link.passive_source == PassiveSource::kGripAngle ? passive.grip_angle : passive.jaw_opening;
    return link.passive_scale * source;
  }
  return 0.0;
}

// parent pose -> this link's pose through its joint at value v.
Eigen::Isometry3d child_pose(const Eigen::Isometry3d& parent, const Link& link, double v) noexcept {
  Eigen::Isometry3d pose = parent * link.origin;
  switch (link.joint_type) {
    case JointType::kRevolute:
      pose.rotate(Eigen::AngleAxisd(v, link.axis));
      break;
    case JointType::kPrismatic:
      pose.translate(v * link.axis);
      break;
    case JointType::kFixed:
      break;
  }
  return pose;
}

bool valid_call(const RobotModel& model, const KinematicsWorkspace& ws,
                const Eigen::Ref<const Eigen::VectorXd>& q, LinkIndex link) noexcept {
  return q.size() == model.num_actuated() && link >= 0 && link < model.num_links() &&
         ws.num_links() == model.num_links();
}

// Fills ws poses along root..link and leaves the path (root first) in ws chain.
void update_chain(const RobotModel& model, KinematicsWorkspace& ws,
                  const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                  LinkIndex link) noexcept {
  auto& chain = KinematicsAccess::chain(ws);
  auto& poses = KinematicsAccess::poses(ws);
  chain.clear();  // capacity reserved for every link: no allocation
  for (LinkIndex i = link; i >= 0; i = model.links()[static_cast<std::size_t>(i)].parent) {
    chain.push_back(i);
  }
  poses[static_cast<std::size_t>(chain.back())] = Eigen::Isometry3d::Identity();
  for (auto it = chain.rbegin() + 1; it < chain.rend(); ++it) {
    const Link& l = model.links()[static_cast<std::size_t>(*it)];
    poses[static_cast<std::size_t>(*it)] =
        child_pose(poses[static_cast<std::size_t>(l.parent)], l, joint_value(l, q, passive));
  }
}

Eigen::Isometry3d nan_pose() noexcept {
  Eigen::Isometry3d p;
  p.matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  return p;
}

// d(point)/d(joint value) of the joint leading to chain link i.
Eigen::Vector3d column(const Link& l, const Eigen::Isometry3d& link_pose,
                       const Eigen::Vector3d& point) noexcept {
  const Eigen::Vector3d axis_world = link_pose.linear() * l.axis;
  if (l.joint_type == JointType::kPrismatic) return axis_world;
  return axis_world.cross(point - link_pose.translation());
}

}  // namespace

bool update_all_poses(const RobotModel& model, KinematicsWorkspace& ws,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const PassiveState& passive) noexcept {
  if (!valid_call(model, ws, q, 0)) return false;
  auto& poses = KinematicsAccess::poses(ws);
  const auto& links = model.links();
  poses[0] = Eigen::Isometry3d::Identity();
  for (std::size_t i = 1; i < links.size(); ++i) {
    const Link& l = links[i];
    poses[i] = child_pose(poses[static_cast<std::size_t>(l.parent)], l, joint_value(l, q, passive));
  }
  return true;
}

Eigen::Isometry3d link_pose(const RobotModel& model, KinematicsWorkspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                            LinkIndex link) noexcept {
  if (!valid_call(model, ws, q, link)) return nan_pose();
  update_chain(model, ws, q, passive, link);
  return ws.pose(link);
}

Eigen::Vector3d link_position(const RobotModel& model, KinematicsWorkspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& q,
                              const PassiveState& passive, LinkIndex link) noexcept {
  return link_pose(model, ws, q, passive, link).translation();
}

bool position_jacobian(const RobotModel& model, KinematicsWorkspace& ws,
                       const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                       LinkIndex link, Eigen::Ref<Eigen::Matrix3Xd> jacobian,
                       Eigen::Vector3d* position) noexcept {
  if (!valid_call(model, ws, q, link) || jacobian.cols() != model.num_actuated()) return false;
  update_chain(model, ws, q, passive, link);
  const Eigen::Vector3d point = ws.pose(link).translation();
  jacobian.setZero();
  for (LinkIndex i : KinematicsAccess::chain(ws)) {
    const Link& l = model.links()[static_cast<std::size_t>(i)];
    if (l.actuated_index >= 0) jacobian.col(l.actuated_index) = column(l, ws.pose(i), point);
  }
  if (position != nullptr) *position = point;
  return true;
}

bool passive_jacobian(const RobotModel& model, KinematicsWorkspace& ws,
                      const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                      LinkIndex link, Eigen::Ref<Eigen::Matrix<double, 3, 2>> jacobian) noexcept {
  if (!valid_call(model, ws, q, link)) return false;
  update_chain(model, ws, q, passive, link);
  const Eigen::Vector3d point = ws.pose(link).translation();
  jacobian.setZero();
  for (LinkIndex i : KinematicsAccess::chain(ws)) {
    const Link& l = model.links()[static_cast<std::size_t>(i)];
    if (l.passive_index < 0) continue;
    const int col = l.passive_source == PassiveSource::kGripAngle ? 0 : 1;
    jacobian.col(col) += l.passive_scale * column(l, ws.pose(i), point);
  }
  return true;
}

}  // namespace tweezers::model
