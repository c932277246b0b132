#pragma once
// A World on the project's URDF with a camera and grip built here (plain data), so the
// world tests do not depend on the shipped camera/tweezers files.
#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "model/kinematics.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim::testing {

inline std::string source_dir() {
  const char* dir = std::getenv("TWEEZERS_SOURCE_DIR");
  return dir ? dir : ".";
}

inline model::RobotModel load_robot() {
  return model::RobotModel::from_urdf_file(source_dir() + "/config/robot/hand.urdf");
}

inline Eigen::Vector3d home_tip(const model::RobotModel& robot) {
  model::KinematicsWorkspace ws(robot);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  return model::link_position(robot, ws, q, {0.0, 0.015}, robot.link_index("tweezers_tip"));
}

// docs/frames.md: on the side at y < 0 looking along +y, x_C = x_W, y_C = -z_W.
inline model::Camera side_camera(const Eigen::Vector3d& look_at) {
  model::CameraIntrinsics in{2400.0, 2400.0, 639.5, 511.5, 1280, 1024};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitX();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitY();
  pose.linear() = r;
  pose.translation() = look_at + Eigen::Vector3d(0.0, -0.5, 0.0);
  return model::Camera(in, pose);
}

inline model::GripModel grip_model() {
  return model::GripModel{model::FingerSkin(model::youngs_modulus_from_shore_a(30.0), 0.008, 0.003),
                          {0.8, 0.6},
                          model::TweezersSpring(200.0, 3.0, 0.015)};
}

inline Scenario upward_scenario() {
  Scenario s;
  s.name = "test_upward";
  s.kind = Case::kUpward;
  s.duration_s = 0.8;
  s.window_s = 0.2;
  s.hold_s = 0.1;
  s.noise_sigma = {0.0, 0.0};
  s.table_friction = {0.0, 0.0};
  return s;
}

inline Range fixed(double v) {
  return {v, v};
}

struct WorldFixture {
  model::RobotModel robot = load_robot();
  Eigen::Vector3d tip0 = home_tip(robot);
  model::Camera camera = side_camera(tip0);
  WorldParams params = [] {
    WorldParams p;
    p.initial_grip_force = 2.9;  // below the preload (3 N): tips open, tool held
    return p;
  }();
  World world{robot, camera, grip_model(), params};

  // Tweezers axis at home, for placing the grain between the arms.
  Eigen::Vector3d tool_x() const { return world.tool_pose().linear().col(0); }

  HandCommand hold(double grip, bool close) const {
    HandCommand c;
    c.mode = CommandMode::kHold;
    c.qdot_d = Eigen::VectorXd::Zero(robot.num_actuated());
    c.q_d = Eigen::VectorXd::Zero(robot.num_actuated());
    c.grip_force = grip;
    c.close = close;
    return c;
  }

  // Joint velocities that move the tip with world velocity v (least squares on the
  // tip's position Jacobian at the current configuration).
  HandCommand tip_velocity(const Eigen::Vector3d& v, double grip) {
    model::KinematicsWorkspace ws(robot);
    Eigen::Matrix3Xd j(3, robot.num_actuated());
    model::position_jacobian(robot, ws, world.q(), world.passive(),
                             robot.link_index("tweezers_tip"), j);
    HandCommand c = hold(grip, false);
    c.mode = CommandMode::kVelocity;
    c.qdot_d = j.completeOrthogonalDecomposition().solve(v);
    return c;
  }

  // Minimum-norm joint velocities for a vertical tip speed alone (x and y left free),
  // which stays clear of the joint limits over a few cm of descent.
  HandCommand tip_vertical(double vz, double grip) {
    model::KinematicsWorkspace ws(robot);
    Eigen::Matrix3Xd j(3, robot.num_actuated());
    model::position_jacobian(robot, ws, world.q(), world.passive(),
                             robot.link_index("tweezers_tip"), j);
    // The wrist pitch alone: one smooth rotation, no joint near its limit.
    const int wrist = *robot.find_actuated("wrist_pitch");
    HandCommand c = hold(grip, false);
    c.mode = CommandMode::kVelocity;
    c.qdot_d[wrist] = vz / j(2, wrist);
    return c;
  }
};

}  // namespace tweezers::sim::testing
