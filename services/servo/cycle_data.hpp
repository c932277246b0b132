#pragma once
// What one servo cycle works on, apart from the controller's model (Pinocchio's const
// Model + Data): the measured state, the one forward-kinematics pass at it and what
// follows from it, and the reference each strategy turns it into. Sized once when the
// controller is built; each step overwrites it, so nothing is allocated per cycle.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_model.hpp"

namespace tweezers::servo {

struct CycleData {
  explicit CycleData(int joints)
      : q(Eigen::VectorXd::Zero(joints)), image_j(Eigen::Matrix2Xd::Zero(2, joints)) {}

  Eigen::VectorXd q;                      // measured actuated joints
  model::PassiveState passive;            // measured passive joint and tip gap
  Eigen::Matrix2Xd image_j;               // d(tip u, v)/dq at the measured state (Eq. 7)
  Eigen::Vector2d tip_uv_model;           // the tip as the model projects it
  Eigen::Vector3d tip_world;              // the tip point, world, from the same pass
  Eigen::Isometry3d tool_world;           // the tool link, world, from the same pass
  double xi_u = 0.0, xi_v = 0.0;          // the tip in the image: tracked, else the model's
  double joint_du = 0.0, joint_dv = 0.0;  // its image velocity from the joint speeds
  double tip_du = 0.0, tip_dv = 0.0;      // tracked, else the joint speeds'
  double jaw_u = 0.0,
         jaw_v = 0.0;  // the aim point's offset from the tip (downward, plane touchdown)
};

// The image law's reference: k * e + ff is the desired tip image velocity (Eq. 8).
struct Reference {
  double e_u = 0.0, e_v = 0.0;    // desired minus measured tip [px]
  double ff_u = 0.0, ff_v = 0.0;  // feedforward [px/s]
};

// What the grasp decides on: how far off and how fast, with its own tolerance.
struct CloseCheck {
  double error_px = 0.0;
  double within_px = 0.0;  // 0: the grasp's configured tolerance
  double relative_speed = 0.0;
};

}  // namespace tweezers::servo
