#pragma once
// The grip analysis the servo and the sim share (Sec. II and III-A): which contact state
// a grip force gives under a tool load, and the grip forces that select a state —
// point contact when the tip touches the table, soft-finger contact in the air.
//
// The load at the passive joint comes from the tool's weight, the grip's acceleration and
// the table's reaction at the tip (passive_joint_load). Its moment about the grip normal
// (the passive joint's axis) is M_n; its component in the contact plane is F_t.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/contact.hpp"
#include "model/finger_skin.hpp"
#include "model/tweezers_spring.hpp"

namespace tweezers::model {

// Translational friction between skin and tweezers (Eqs. 1-2 take the rotational ones
// from the skin, finger_skin.hpp).
struct TranslationalFriction {
  double mu_ts = 0.0;  // static
  double mu_td = 0.0;  // dynamic, <= mu_ts
};

// Everything about the grip that does not change during a run (config/robot/tweezers.yaml
// through tool_params.hpp).
struct GripModel {
  FingerSkin skin;
  TranslationalFriction friction;
  TweezersSpring spring;
};

struct ToolLoad {
  double tangential_force = 0.0;  // F_t [N], >= 0
  double normal_moment = 0.0;     // M_n [N m], >= 0 (magnitude)
  double signed_moment = 0.0;     // M_n with its sign about the grip axis (+ = positive
                                  // grip_angle direction), for the sim's dynamics
};

// The tool as a rigid body, in the frame of the link after the passive joint (origin on
// the grip axis).
struct ToolInertia {
  double mass = 0.0;                              // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // [m], tool frame
  double inertia_about_axis = 0.0;                // about the grip axis through the
                                                  // grip point [kg m^2]
};

// The load the fingers must carry to move the tool with the grip, in world frame:
//   world_from_tool  pose of the tool frame (origin on the grip axis)
//   grip_axis_world  unit grip normal (the passive joint's axis) in world
//   grip_accel       linear acceleration of the grip point [m/s^2]
//   angular_accel    tool angular acceleration about the grip axis [rad/s^2]
//   gravity          e.g. (0, 0, -9.81)
//   tip_force        external force on the tool (the table's reaction) [N], applied at
//   tip_point        (world)
// Newton-Euler: the fingers supply F = m (a_com - g) - F_tip and, about the grip axis,
// M = I alpha + (r_com x m (a_com - g) - r_tip x F_tip) . axis, with a_com = grip_accel
// (the rotation's own centripetal term is neglected: grip_angle rates are small).
ToolLoad passive_joint_load(const ToolInertia& tool, const Eigen::Isometry3d& world_from_tool,
                            const Eigen::Vector3d& grip_axis_world,
                            const Eigen::Vector3d& grip_accel, double angular_accel,
                            const Eigen::Vector3d& gravity, const Eigen::Vector3d& tip_force,
                            const Eigen::Vector3d& tip_point) noexcept;

struct GripAnalysis {
  bool valid = false;           // false: grip force < 0 or beyond the skin (Eq. 6)
  double normal_force = 0.0;    // F_n [N]
  double deformation = 0.0;     // d [m]
  double contact_radius = 0.0;  // c [m]
  double mu_rs = 0.0;           // [m]
  double mu_rd = 0.0;           // [m]
  double max_tangential = 0.0;  // mu_ts F_n [N]: largest F_t held without slip
  double max_moment = 0.0;      // mu_rs F_n [N m]: largest M_n held without turning
  double tip_opening = 0.0;     // tweezers tip gap at this squeeze [m]
  ContactState state = ContactState::kSliding;
};

GripAnalysis analyze_grip(const GripModel& grip, double normal_force,
                          const ToolLoad& load) noexcept;

// The grip forces for which the passive joint is in point contact under `load`:
// F_t/mu_ts < F_n < F_turn, where F_turn solves mu_rs(F) F = M_n. Empty (exists false)
// when F_turn <= F_t/mu_ts: the tool slides before it can turn.
struct ForceWindow {
  bool exists = false;
  double lower = 0.0;  // [N], exclusive
  double upper = 0.0;  // [N], exclusive
};
ForceWindow point_contact_window(const GripModel& grip, const ToolLoad& load) noexcept;

// The grip forces for soft-finger contact: F_n > max(F_t/mu_ts, F_turn) and below the
// skin's max_force(). Empty when the skin cannot hold M_n.
ForceWindow soft_finger_window(const GripModel& grip, const ToolLoad& load) noexcept;

// F_turn alone: the grip force at which mu_rs(F) F = M_n with mu_rs from mu_ts (0 for
// M_n = 0; +inf when the skin cannot reach it).
double turning_force(const FingerSkin& skin, double mu_ts, double normal_moment) noexcept;

}  // namespace tweezers::model
