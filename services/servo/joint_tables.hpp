#pragma once
// The per-joint tables the controller derives from its config and the robot's limits
// once, at construction: speed and acceleration bounds, the image task's weights and
// the null-space posture with its limits.
#include "model/robot_model.hpp"
#include "services/servo/config.hpp"
#include "services/servo/null_space.hpp"
#include "services/servo/types.hpp"

namespace tweezers::servo {

struct JointTables {
  JointVec weights;  // speed bound of a task joint, 0 for the others
  JointVec speed;    // velocity limit times speed_fraction
  JointVec accel;    // speed over accel_time_s
  JointVec rest;     // the posture, 0 for joints it does not name
  JointLimits limits;
};

// Throws common::ConfigError naming the config's key: a joint without a velocity limit,
// a task joint that is not actuated, a posture joint not among task_joints or outside its
// limits.
JointTables joint_tables(const ServoConfig& cfg, const model::RobotModel& robot);

}  // namespace tweezers::servo
