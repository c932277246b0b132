#pragma once
// The robot as parsed once from URDF: a constant tree of links, each reached from its
// parent through one joint (Pinocchio's Model; the per-cycle scratch is
// KinematicsWorkspace in kinematics.hpp).
//
// Joints come in three kinds:
//   - actuated: every movable joint not listed as passive. Their order is the URDF's
//     document order; q, qdot, limits and Jacobian columns follow it; model_hash names it.
//   - passive: the tweezers' grip (a revolute joint at the thumb contact, Sec. II-A) and
//     the tweezers' jaws. They have no actuator, so their values come from the contact
//     state, not from q: a PassiveState{grip_angle, jaw_opening} is passed beside q, and
//     ModelOptions::passive says which URDF joint takes which value (and with what scale).
//   - fixed.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tweezers::model {

enum class JointType { kFixed, kRevolute, kPrismatic };

// Limits of one actuated joint, in the actuated order (SI: rad or m, rad/s or m/s, N m or N).
struct JointLimit {
  std::string name;
  JointType type = JointType::kRevolute;
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
};

// The unactuated degrees of freedom of the tool.
struct PassiveState {
  double grip_angle = 0.0;   // rotation of the tweezers about the grip normal [rad]
  double jaw_opening = 0.0;  // gap between the two tips [m]
};

enum class PassiveSource { kGripAngle, kJawOpening };

// joint value = scale * (the PassiveState field named by source)
struct PassiveJointSpec {
  std::string joint;
  PassiveSource source = PassiveSource::kGripAngle;
  double scale = 1.0;
};

// The passive joints of config/robot/hand.urdf: the grip, and each jaw moving by half the
// tip gap (the right jaw's URDF axis points the other way).
std::vector<PassiveJointSpec> default_passive_joints();

struct ModelOptions {
  std::vector<PassiveJointSpec> passive = default_passive_joints();
};

struct Inertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link axes
};

// A visual primitive of a link, for the renderer (meshes are not used by this project).
struct VisualShape {
  enum class Kind { kSphere, kCylinder, kBox };
  Kind kind = Kind::kSphere;
  // sphere: (radius, 0, 0); cylinder: (radius, length, 0) along its z; box: full sizes.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

using LinkIndex = int;

struct Link {
  std::string name;
  LinkIndex parent = -1;  // -1 for the root; parents always precede children
  std::string joint;      // the joint from the parent ("" for the root)
  JointType joint_type = JointType::kFixed;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  int actuated_index = -1;                                   // column of q, or -1
  int passive_index = -1;  // index into ModelOptions::passive, or -1
  PassiveSource passive_source = PassiveSource::kGripAngle;
  double passive_scale = 0.0;
  Inertial inertial;
  std::vector<VisualShape> visuals;
};

class RobotModel {
 public:
  // Throws ModelError naming the file and the joint/link at fault: unreadable file,
  // XML/URDF errors reported by urdfdom, a link that is the child of two joints (a
  // cycle), a missing link, a movable joint without limits, lower > upper, a negative
  // velocity or effort limit, a zero axis, continuous/floating/planar/mimic joints
  // (unsupported), a passive joint that is not in the URDF or is fixed.
  static RobotModel from_urdf_file(const std::string& path, const ModelOptions& options = {});
  // As from_urdf_file; `name` stands for the file in messages.
  static RobotModel from_urdf_string(const std::string& xml, const std::string& name,
                                     const ModelOptions& options = {});

  const std::string& name() const { return name_; }
  int num_actuated() const { return static_cast<int>(actuated_names_.size()); }
  const std::vector<std::string>& actuated_joint_names() const { return actuated_names_; }
  const std::vector<JointLimit>& joint_limits() const { return limits_; }
  // FNV-1a 32 of actuated_joint_names() joined by ','.
  std::uint32_t model_hash() const { return hash_; }
  const std::vector<PassiveJointSpec>& passive_joints() const { return passive_; }
  // The URDF limits of each passive joint, in passive_joints() order (joint values, so a
  // jaw's upper limit is half the largest tip gap when its scale is 0.5).
  const std::vector<JointLimit>& passive_joint_limits() const { return passive_limits_; }

  int num_links() const { return static_cast<int>(links_.size()); }
  const std::vector<Link>& links() const { return links_; }
  const Link& link(LinkIndex index) const { return links_.at(static_cast<std::size_t>(index)); }
  std::optional<LinkIndex> find_link(std::string_view name) const;
  // Throws ModelError listing nothing but the missing name (tools print it as is).
  LinkIndex link_index(std::string_view name) const;
  // Index of an actuated joint by name, or nullopt.
  std::optional<int> find_actuated(std::string_view joint) const;

  // True when every q_i lies within [lower_i, upper_i] (q must have num_actuated() rows).
  bool within_limits(const Eigen::Ref<const Eigen::VectorXd>& q) const noexcept;

 private:
  RobotModel() = default;
  friend class UrdfLoader;
  std::string name_;
  std::vector<Link> links_;
  std::vector<std::string> actuated_names_;
  std::vector<JointLimit> limits_;
  std::vector<PassiveJointSpec> passive_;
  std::vector<JointLimit> passive_limits_;
  std::uint32_t hash_ = 0;
};

}  // namespace tweezers::model
