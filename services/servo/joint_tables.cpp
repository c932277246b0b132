#include "services/servo/joint_tables.hpp"

#include <string>

#include "common/config.hpp"

namespace tweezers::servo {

namespace {

[[noreturn]] void config_fail(const std::string& where, const std::string& what) {
  throw common::ConfigError(where + ": " + what);
}

}  // namespace

JointTables joint_tables(const ServoConfig& cfg, const model::RobotModel& robot) {
  const int n = robot.num_actuated();
  const auto& lim = robot.joint_limits();
  JointTables t;
  t.weights = JointVec::Zero(n);
  t.speed.resize(n);
  t.accel.resize(n);
  t.rest = JointVec::Zero(n);
  t.limits.lower.resize(n);
  t.limits.upper.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& l = lim[static_cast<std::size_t>(i)];
    t.speed(i) = l.velocity * cfg.speed_fraction;
    t.accel(i) = t.speed(i) / cfg.accel_time_s;
    t.limits.lower(i) = l.lower;
    t.limits.upper(i) = l.upper;
    if (!(t.speed(i) > 0.0)) {
      config_fail(cfg.task_joints_where, "joint '" + l.name + "' has no velocity limit");
    }
  }
  t.limits.speed = t.speed;
  for (const std::string& name : cfg.task_joints) {
    const auto index = robot.find_actuated(name);
    if (!index) config_fail(cfg.task_joints_where, "'" + name + "' is not an actuated joint");
    t.weights(*index) = t.speed(*index);
  }
  for (const JointValue& p : cfg.posture) {
    const auto index = robot.find_actuated(p.joint);
    if (!index || t.weights(*index) == 0.0) {
      config_fail(cfg.posture_where, "'" + p.joint + "' is not one of task_joints");
    }
    if (p.value < t.limits.lower(*index) || p.value > t.limits.upper(*index)) {
      config_fail(cfg.posture_where, "posture of '" + p.joint + "' is outside its limits");
    }
    t.rest(*index) = p.value;
  }
  return t;
}

}  // namespace tweezers::servo
