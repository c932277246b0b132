#pragma once
// The simulated cell on plain data: the hand's joints, the tweezers held at the passive
// joint (Sec. II), the table, the grain, and the trial's outcome. All geometry and contact
// physics come from model/ (kinematics, camera, grip analysis); this class only integrates
// them in time. One World per process; reset() starts a trial, step() advances one
// substep, and nothing allocates or throws after construction.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include <array>
#include "model/camera.hpp"
#include "model/grip.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "sim/world/actuator.hpp"
#include "sim/world/outcome.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/target.hpp"

#include "sim/world/world_params.hpp"

namespace tweezers::sim {

// The gravity the world runs under [m/s^2] (z up).
inline const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

enum class CommandMode { kHold, kVelocity, kPosition };

// What hand/joint_command asks for, already checked (model_hash, count) by the caller.
struct HandCommand {
  CommandMode mode = CommandMode::kHold;
  Eigen::VectorXd qdot_d;   // num_actuated
  Eigen::VectorXd q_d;      // num_actuated
  double grip_force = 0.0;  // requested squeeze [N]
  bool close = false;       // squeeze past the spring's preload until the tips close
};

// Everything sim/ground_truth and hand/joint_state report, as plain values.
struct Truth {
  double t = 0.0;
  std::uint64_t step = 0;
  Eigen::Vector3d target_pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_pos = Eigen::Vector3d::Zero();  // tweezers frame origin (on the grip axis)
  Eigen::Vector3d grip_vel = Eigen::Vector3d::Zero();
  bool target_visible = false;
  Eigen::Vector2d target_uv = Eigen::Vector2d::Zero();
  Eigen::Vector2d tip_uv = Eigen::Vector2d::Zero();
  double target_radius_px = 0.0;
  double passive_angle = 0.0;
  double passive_rate = 0.0;
  model::ContactState contact = model::ContactState::kSoftFinger;
  bool tip_on_table = false;
  double table_force = 0.0;  // normal reaction at the tip [N]
  double squeeze = 0.0;      // grip normal force [N]
  double tip_gap = 0.0;      // [m]
  bool held = false;
  Outcome outcome = Outcome::kRunning;
  double first_visible_time = -1.0;
  double outcome_time = -1.0;
};

class World {
 public:
  // Throws model::ModelError when the URDF lacks the links the sim needs (tweezers,
  // tweezers_tip) or the joints' limits cannot give an actuator.
  World(const model::RobotModel& robot, const model::Camera& camera, const model::GripModel& grip,
        WorldParams params);

  // Starts a trial: home configuration, the grain drawn from the scenario and seed.
  // Throws model::ModelError when the scenario's finger hardness gives no usable skin.
  void reset(const Scenario& scenario, std::uint64_t seed);
  // Takes effect from the next step (the sample-and-hold of a real controller), or,
  // with params().command_delay_frames = d, when the d-th command after it arrives (the
  // servo sends one per frame: d frames of extra latency).
  void set_command(const HandCommand& command) noexcept;
  // The servo reported GRASP_FAILED for this trial.
  void servo_gave_up() noexcept { servo_failed_ = true; }
  // One substep of params().substep_s.
  void step() noexcept;
  // Steps until sim time t (whole substeps).
  void run_until(double t) noexcept;

  const Truth& truth() const noexcept { return truth_; }
  const Eigen::VectorXd& q() const noexcept { return q_; }
  const Eigen::VectorXd& qdot() const noexcept { return qdot_; }
  const Eigen::VectorXd& effort() const noexcept { return effort_; }
  const model::PassiveState& passive() const noexcept { return passive_; }
  const TrialDraw& draw() const noexcept { return draw_; }
  const Scenario& scenario() const noexcept { return scenario_; }
  const WorldParams& params() const noexcept { return params_; }
  const model::RobotModel& robot() const noexcept { return robot_; }
  const model::Camera& camera() const noexcept { return camera_; }
  // Tweezers frame (origin on the grip axis, x along the tweezers) in world.
  const Eigen::Isometry3d& tool_pose() const noexcept { return tool_pose_; }
  std::uint64_t saturated_commands() const noexcept { return saturated_; }
  std::uint64_t slip_steps() const noexcept { return slip_steps_; }

 private:
  void kinematics() noexcept;
  static void copy_command(HandCommand& to, const HandCommand& from) noexcept;
  void passive_joint(double dt) noexcept;
  void squeeze(double dt) noexcept;
  void grain(double dt, StepEvents& events) noexcept;
  void observe(StepEvents& events) noexcept;

  const model::RobotModel& robot_;
  const model::Camera& camera_;
  model::GripModel base_grip_;
  model::GripModel grip_;  // this trial's (scenario hardness, friction draw)
  WorldParams params_;
  model::KinematicsWorkspace ws_;
  model::LinkIndex tool_link_;
  model::LinkIndex tip_link_;
  model::ToolInertia tool_;
  std::vector<ActuatorLimit> limits_;
  std::vector<double> inertia_;  // reflected, per actuated joint

  Scenario scenario_;
  TrialDraw draw_;
  TargetParams target_params_;
  TargetState target_;
  TrialJudge judge_{JudgeParams{}};
  Eigen::Vector3d tip_home_ = Eigen::Vector3d::Zero();

  Eigen::VectorXd q_, qdot_, qdot_prev_, effort_, qdot_cmd_;
  HandCommand command_;
  // Commands waiting out command_delay_frames (a ring, sized at construction).
  std::array<HandCommand, kMaxCommandDelayFrames> delayed_;
  std::size_t delay_head_ = 0;
  std::size_t delay_count_ = 0;
  model::PassiveState passive_;
  double passive_rate_ = 0.0;
  bool stuck_ = true;  // passive joint in soft-finger contact
  double squeeze_ = 0.0;
  Eigen::Isometry3d tool_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d tip_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_vel_prev_ = Eigen::Vector3d::Zero();
  // The tips' acceleration as the held grain feels it: low-passed over ~1 ms, because
  // the rigid stick-slip and actuator models change the tip velocity within one 0.1 ms
  // step (thousands of m/s^2 for a step) that the compliant skin, arms and grain never
  // transmit.
  Eigen::Vector3d tip_acc_felt_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grip_acc_ = Eigen::Vector3d::Zero();
  double hand_pitch_prev_ = 0.0;
  double hand_rate_ = 0.0;
  double hand_accel_ = 0.0;
  Eigen::Vector3d slip_ = Eigen::Vector3d::Zero();  // tweezers slid in the grip [m]
  Eigen::Vector3d slip_vel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d table_force_ = Eigen::Vector3d::Zero();
  bool held_ = false;
  // The squeeze has reached the grain (the arms press on it): from then on a squeeze
  // below the grain's diameter's means the grip let go. Before, the grain is caught
  // between the closing arms, not yet pressed.
  bool pressed_ = false;
  Eigen::Vector3d held_offset_ = Eigen::Vector3d::Zero();  // grain centre in the tool frame
  double last_seen_ = -1.0;
  bool servo_failed_ = false;
  bool fresh_ = true;  // first step of a trial: no history for finite differences
  std::uint64_t step_ = 0;
  std::uint64_t saturated_ = 0;
  std::uint64_t slip_steps_ = 0;
  Truth truth_;
};

}  // namespace tweezers::sim
