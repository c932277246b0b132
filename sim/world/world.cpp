#include "sim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/model_error.hpp"
#include "model/tool_params.hpp"

namespace tweezers::sim {

namespace {

// Pitch of the tweezers' long axis below the horizontal, about the grip axis (+y).
double pitch_of(const Eigen::Isometry3d& pose) noexcept {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(-x.z(), x.x());
}

}  // namespace

World::World(const model::RobotModel& robot, const model::Camera& camera,
             const model::GripModel& grip, WorldParams params)
    : robot_(robot),
      camera_(camera),
      base_grip_(grip),
      grip_(grip),
      params_(params),
      ws_(robot),
      tool_link_(robot.link_index("tweezers")),
      tip_link_(robot.link_index("tweezers_tip")),
      tool_(model::tool_inertia(robot)) {
  if (!(tool_.inertia_about_axis > 0.0)) {
    throw model::ModelError("sim: the tweezers link has no inertia about the grip axis");
  }
  for (const auto& j : robot.joint_limits()) {
    const double inertia =
        j.type == model::JointType::kPrismatic ? params_.slider_mass : params_.revolute_inertia;
    if (!(j.effort > 0.0) || !(j.velocity > 0.0)) {
      throw model::ModelError("sim: joint '" + j.name +
                              "' needs positive velocity and effort limits to be simulated");
    }
    limits_.push_back({j.lower, j.upper, j.velocity, j.effort / inertia});
    inertia_.push_back(inertia);
  }
  const auto n = static_cast<Eigen::Index>(limits_.size());
  q_ = qdot_ = qdot_prev_ = effort_ = qdot_cmd_ = Eigen::VectorXd::Zero(n);
  command_.qdot_d = command_.q_d = Eigen::VectorXd::Zero(n);
  for (auto& d : delayed_) d.qdot_d = d.q_d = Eigen::VectorXd::Zero(n);
}

void World::reset(const Scenario& scenario, std::uint64_t seed) {
  scenario_ = scenario;
  draw_ = sample_trial(scenario, seed);
  // The scenario's silicone and this trial's friction draw on the model's fingertip.
  const model::FingerSkin& skin = base_grip_.skin;
  grip_ = base_grip_;
  grip_.skin = model::FingerSkin(model::youngs_modulus_from_shore_a(scenario.shore_a),
                                 skin.radius(), skin.thickness());
  grip_.friction.mu_ts = base_grip_.friction.mu_ts * draw_.finger_friction_scale;
  grip_.friction.mu_td = base_grip_.friction.mu_td * draw_.finger_friction_scale;

  for (Eigen::Index i = 0; i < q_.size(); ++i) {
    const auto& lim = limits_[static_cast<std::size_t>(i)];
    q_[i] = std::clamp(0.0, lim.lower, lim.upper);
  }
  qdot_.setZero();
  qdot_prev_.setZero();
  effort_.setZero();
  qdot_cmd_.setZero();
  command_.mode = CommandMode::kHold;
  command_.qdot_d.setZero();
  command_.q_d = q_;
  command_.grip_force = params_.initial_grip_force;
  command_.close = false;
  delay_head_ = delay_count_ = 0;
  squeeze_ = std::min(params_.initial_grip_force, 0.999 * grip_.skin.max_force());
  passive_ = {0.0, grip_.spring.opening(squeeze_)};
  passive_rate_ = 0.0;
  stuck_ = true;
  slip_.setZero();
  slip_vel_.setZero();
  table_force_.setZero();
  held_ = false;
  pressed_ = false;
  tip_acc_felt_.setZero();
  // The finite-difference state too: the trial's first truth (and the motion blur of its
  // first frame) would otherwise carry the previous trial's tip and grip velocities.
  tip_vel_.setZero();
  tip_vel_prev_.setZero();
  grip_vel_.setZero();
  grip_acc_.setZero();
  hand_rate_ = hand_accel_ = 0.0;
  held_offset_.setZero();
  last_seen_ = -1.0;
  servo_failed_ = false;
  step_ = 0;
  saturated_ = 0;
  slip_steps_ = 0;
  fresh_ = true;
  kinematics();
  tip_home_ = tip_;

  const double r = scenario.radius;
  target_params_ = TargetParams{};
  target_params_.radius = r;
  target_params_.mass = scenario.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  target_params_.gravity = -kGravity.z();
  target_params_.table = scenario.kind == Case::kPlane;
  target_params_.table_friction = draw_.table_friction;
  target_params_.restitution = scenario.restitution;
  target_ = TargetState{};
  target_.p = {tip_home_.x() + draw_.start_x, draw_.start_y, tip_home_.z() + draw_.start_z};
  target_.v = {draw_.vel_x, draw_.vel_y, draw_.vel_z};
  if (scenario.kind == Case::kPlane) {
    target_.p.z() = r;
    target_.on_table = true;
  }
  judge_ = TrialJudge(JudgeParams{scenario.window_s, scenario.hold_s});
  truth_ = Truth{};
  StepEvents events;
  observe(events);
}

void World::copy_command(HandCommand& to, const HandCommand& from) noexcept {
  to.mode = from.mode;
  if (from.qdot_d.size() == to.qdot_d.size()) to.qdot_d = from.qdot_d;
  if (from.q_d.size() == to.q_d.size()) to.q_d = from.q_d;
  to.grip_force = from.grip_force;
  to.close = from.close;
}

void World::set_command(const HandCommand& command) noexcept {
  const auto delay = static_cast<std::size_t>(params_.command_delay_frames);
  if (delay == 0) {
    copy_command(command_, command);
    return;
  }
  // The oldest waiting command is applied once `delay` newer ones have come.
  HandCommand& slot = delayed_[delay_head_];
  if (delay_count_ == delay) {
    copy_command(command_, slot);
  } else {
    ++delay_count_;
  }
  copy_command(slot, command);
  delay_head_ = (delay_head_ + 1) % delay;
}

void World::kinematics() noexcept {
  tool_pose_ = model::link_pose(robot_, ws_, q_, passive_, tool_link_);
  tool_pose_.pretranslate(slip_);
  tip_ = model::link_position(robot_, ws_, q_, passive_, tip_link_) + slip_;
}

void World::squeeze(double dt) noexcept {
  // The thumbs squeeze at a finite rate, so the tips close at a finite speed; "close"
  // drives the squeeze past the spring's closed force.
  const auto& spring = grip_.spring;
  double want = command_.grip_force;
  if (command_.close) want = std::max(want, spring.closed_force() * 1.05);
  want = std::clamp(want, 0.0, 0.999 * grip_.skin.max_force());
  const double max_step = params_.squeeze_rate * dt;
  squeeze_ += std::clamp(want - squeeze_, -max_step, max_step);
  double opening = spring.opening(squeeze_);
  // A held grain keeps the tips apart by its diameter.
  if (held_) opening = std::max(opening, 2.0 * scenario_.radius);
  passive_.jaw_opening = opening;
}

void World::observe(StepEvents& events) noexcept {
  truth_.t = static_cast<double>(step_) * params_.substep_s;
  truth_.step = step_;
  truth_.target_pos = target_.p;
  truth_.target_vel = target_.v;
  truth_.tip_pos = tip_;
  truth_.tip_vel = tip_vel_;
  truth_.grip_pos = tool_pose_.translation();
  truth_.grip_vel = grip_vel_;
  Eigen::Vector2d uv;
  const bool projected = camera_.project(target_.p, uv);
  const double depth = camera_.depth(target_.p);
  truth_.target_radius_px =
      projected && depth > 0.0 ? camera_.intrinsics().fx * scenario_.radius / depth : 0.0;
  truth_.target_uv = projected ? uv : Eigen::Vector2d::Constant(std::nan(""));
  truth_.target_visible = projected && camera_.in_view(uv, truth_.target_radius_px);
  truth_.tip_uv = camera_.project(tip_);
  truth_.passive_angle = passive_.grip_angle;
  truth_.passive_rate = passive_rate_;
  truth_.tip_on_table = table_force_.z() > 0.0;
  truth_.table_force = table_force_.z();
  truth_.squeeze = squeeze_;
  truth_.tip_gap = passive_.jaw_opening;
  truth_.held = held_;

  events.t = truth_.t;
  events.target_visible = truth_.target_visible;
  if (truth_.target_visible) last_seen_ = truth_.t;
  events.out_of_reach = !held_ && last_seen_ >= 0.0 && !truth_.target_visible &&
                        truth_.t - last_seen_ > params_.lost_after_s;
  events.servo_failed = servo_failed_;
  judge_.update(events);
  truth_.outcome = judge_.outcome();
  truth_.first_visible_time = judge_.first_visible_time();
  truth_.outcome_time = judge_.outcome_time();
}

void World::step() noexcept {
  const double dt = params_.substep_s;
  switch (command_.mode) {
    case CommandMode::kHold:
      qdot_cmd_.setZero();
      break;
    case CommandMode::kVelocity:
      qdot_cmd_ = command_.qdot_d;
      break;
    case CommandMode::kPosition:
      qdot_cmd_ = params_.position_gain * (command_.q_d - q_);
      break;
  }
  qdot_prev_ = qdot_;
  if (step_actuators(limits_, params_.actuator_time_constant_s,
                     std::span<const double>(qdot_cmd_.data(), qdot_cmd_.size()),
                     std::span<double>(q_.data(), q_.size()),
                     std::span<double>(qdot_.data(), qdot_.size()), dt) > 0) {
    ++saturated_;
  }
  for (Eigen::Index i = 0; i < q_.size(); ++i) {
    // Effort the actuator spends accelerating its reflected inertia.
    effort_[i] = (qdot_[i] - qdot_prev_[i]) / dt * inertia_[static_cast<std::size_t>(i)];
  }
  squeeze(dt);
  kinematics();

  // Motion of the grip point and of the hand about the grip axis, by finite differences
  // (the actuators' first-order response keeps them smooth).
  const Eigen::Vector3d grip = tool_pose_.translation() - slip_;
  const double hand_pitch = pitch_of(tool_pose_) - passive_.grip_angle;
  if (fresh_) {
    grip_vel_.setZero();
    grip_acc_.setZero();
    hand_rate_ = hand_accel_ = 0.0;
    tip_vel_.setZero();
  } else {
    const Eigen::Vector3d v = (grip - grip_prev_) / dt;
    grip_acc_ = (v - grip_vel_) / dt;
    grip_vel_ = v;
    double dpitch = hand_pitch - hand_pitch_prev_;
    if (dpitch > std::numbers::pi) dpitch -= 2.0 * std::numbers::pi;
    if (dpitch < -std::numbers::pi) dpitch += 2.0 * std::numbers::pi;
    const double rate = dpitch / dt;
    hand_accel_ = (rate - hand_rate_) / dt;
    hand_rate_ = rate;
  }
  grip_prev_ = grip;
  hand_pitch_prev_ = hand_pitch;

  // The table holds the tip at z >= 0 (plane case): a stiff, damped penalty contact with
  // Coulomb friction, whose moment about the grip decides soft-finger versus point.
  table_force_.setZero();
  if (scenario_.kind == Case::kPlane && tip_.z() < 0.0) {
    const double fz =
        std::max(0.0, -params_.table_stiffness * tip_.z() - params_.table_damping * tip_vel_.z());
    const Eigen::Vector2d vxy(tip_vel_.x(), tip_vel_.y());
    const Eigen::Vector2d fxy = -params_.tip_table_friction * fz * vxy / std::max(vxy.norm(), 1e-3);
    table_force_ = {fxy.x(), fxy.y(), fz};
  }
  passive_joint(dt);
  kinematics();
  if (!fresh_) {
    tip_vel_prev_ = tip_vel_;
    tip_vel_ = (tip_ - tip_prev_) / dt;
    constexpr double kFeltTime = 0.001;  // [s]
    const Eigen::Vector3d tip_acc = (tip_vel_ - tip_vel_prev_) / dt;
    tip_acc_felt_ += (tip_acc - tip_acc_felt_) * std::min(1.0, dt / kFeltTime);
  }
  tip_prev_ = tip_;

  StepEvents events;
  grain(dt, events);
  ++step_;
  fresh_ = false;
  observe(events);
}

void World::run_until(double t) noexcept {
  while (truth_.t + 0.5 * params_.substep_s < t) step();
}

}  // namespace tweezers::sim
