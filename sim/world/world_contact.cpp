// The world's contact mechanics, once per substep from World::step: the tweezers'
// passive joint between the fingers (held in soft-finger contact, or slipping), then the
// grain against the table and the tips.
#include <algorithm>
#include <cmath>

#include "sim/world/world.hpp"

namespace tweezers::sim {

namespace {

double sign(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

void World::passive_joint(double dt) noexcept {
  const Eigen::Vector3d axis = tool_pose_.linear().col(1);
  // The moment the fingers must supply to carry the tool rigidly with the hand (soft-finger)
  // and the moment of everything but the tool's own angular acceleration.
  const model::ToolLoad carry = model::passive_joint_load(
      tool_, tool_pose_, axis, grip_acc_, hand_accel_, kGravity, table_force_, tip_);
  const model::ToolLoad rest = model::passive_joint_load(tool_, tool_pose_, axis, grip_acc_, 0.0,
                                                         kGravity, table_force_, tip_);
  const model::GripAnalysis grip = model::analyze_grip(grip_, squeeze_, carry);
  const double fn = grip.valid ? grip.normal_force : 0.0;
  const double hold_static = grip.valid ? grip.mu_rs * fn : 0.0;
  const double hold_dynamic = grip.valid ? grip.mu_rd * fn : 0.0;
  const bool can_stick = std::abs(carry.signed_moment) < hold_static;

  // A rigid finger's contact cannot turn: the passive joint stays where it is.
  if (params_.rigid_fingers || (stuck_ && can_stick)) {
    passive_rate_ = 0.0;
  } else {
    stuck_ = false;
    // Turning: the fingers give the dynamic friction moment against the relative rotation.
    const double m_f = passive_rate_ != 0.0
                           ? -sign(passive_rate_) * hold_dynamic
                           : std::clamp(carry.signed_moment, -hold_dynamic, hold_dynamic);
    const double alpha_abs = (m_f - rest.signed_moment) / tool_.inertia_about_axis;
    const double alpha_rel = alpha_abs - hand_accel_;
    const double next = passive_rate_ + alpha_rel * dt;
    if (passive_rate_ != 0.0 && next * passive_rate_ <= 0.0) {
      passive_rate_ = 0.0;  // relative rotation stopped: friction may hold it again
      stuck_ = can_stick;
    } else {
      passive_rate_ = next;
    }
  }
  passive_.grip_angle += passive_rate_ * dt;
  if (std::abs(passive_.grip_angle) >= params_.passive_limit) {
    passive_.grip_angle =
        std::clamp(passive_.grip_angle, -params_.passive_limit, params_.passive_limit);
    passive_rate_ = 0.0;
  }

  // Translational slip of the tweezers in the grip (Table I's sliding row).
  const double m = tool_.mass;
  Eigen::Vector3d need = m * (grip_acc_ - kGravity) - table_force_;
  need -= axis * axis.dot(need);  // the grip normal's component is the squeeze's business
  const double f_need = need.norm();
  const double f_static = grip.valid ? grip_.friction.mu_ts * fn : 0.0;
  const double f_dynamic = grip.valid ? grip_.friction.mu_td * fn : 0.0;
  if (slip_vel_.isZero() && f_need < f_static) {
    truth_.contact = stuck_ ? model::ContactState::kSoftFinger : model::ContactState::kPoint;
    return;
  }
  ++slip_steps_;
  truth_.contact = model::ContactState::kSliding;
  // Relative to the fingers the tool feels -need; friction opposes the slip.
  Eigen::Vector3d accel = -need / m;
  const double speed = slip_vel_.norm();
  if (speed > 1e-9) {
    accel -= slip_vel_ / speed * (f_dynamic / m);
    const Eigen::Vector3d next = slip_vel_ + accel * dt;
    slip_vel_ = next.dot(slip_vel_) <= 0.0 && f_need < f_static ? Eigen::Vector3d::Zero() : next;
  } else if (f_need > f_dynamic) {
    slip_vel_ = (accel - need / f_need * (f_dynamic / m)) * dt;
  }
  slip_ += slip_vel_ * dt;
}

void World::grain(double dt, StepEvents& events) noexcept {
  const double r = scenario_.radius;
  const auto& spring = grip_.spring;
  if (held_) {
    target_.p = tool_pose_ * held_offset_;
    target_.v = tip_vel_;
    // Squeeze on the grain beyond what holds the tips at its diameter, on two faces.
    const double on_grain = squeeze_ - spring.squeeze_for_opening(2.0 * r);
    const double need = target_params_.mass * (tip_acc_felt_ - kGravity).norm();
    // Caught by the first arm to touch it, the grain is pressed only once the squeeze
    // has closed the gap to its diameter (~13 ms later at the thumbs' squeeze rate);
    // until then it rides between the closing arms, and only a grip opening again
    // (the squeeze falling while not closing) lets it go.
    if (on_grain > 0.0) pressed_ = true;
    const bool let_go = pressed_ ? on_grain <= 0.0 : !command_.close;
    if (let_go || (pressed_ && 2.0 * params_.grain_friction * on_grain < need)) {
      held_ = false;
      pressed_ = false;
      events.released = true;
      target_.on_table = false;
    } else {
      events.held = true;
    }
    return;
  }
  step_target(target_params_, target_, dt);
  const Eigen::Matrix3d& rot = tool_pose_.linear();
  const Eigen::Vector3d d = target_.p - tip_;
  const double along = d.dot(rot.col(0));    // < 0: behind the tip point, between the arms
  const double across = d.dot(rot.col(2));   // off the jaw line in the side view
  const double lateral = d.dot(rot.col(1));  // along the closing direction
  const double gap = passive_.jaw_opening;
  const bool overlaps = along >= -params_.capture_length - r && along <= r &&
                        std::abs(across) <= r + params_.jaw_half_height;
  const bool closing = squeeze_ > spring.preload();
  if (overlaps && closing && 0.5 * gap <= std::abs(lateral) + r) {
    // The nearer arm touches the grain now.
    const Eigen::Vector3d v_rel = target_.v - tip_vel_;
    const bool placed = along >= -params_.capture_length && along <= 0.3 * r &&
                        std::abs(across) <= params_.capture_offset * r;
    if (placed && v_rel.norm() <= params_.flip_speed) {
      held_ = true;
      held_offset_ = tool_pose_.inverse() * target_.p;
      events.held = true;
    } else {
      // Knocked away: the arm's closing motion and the relative velocity both go into it.
      const double side = lateral >= 0.0 ? 1.0 : -1.0;
      const double out = across >= 0.0 ? 1.0 : -1.0;
      target_.v += rot.col(1) * (side * 0.5) + rot.col(2) * (out * (0.3 + v_rel.norm()));
      target_.on_table = false;
      events.flipped = true;
    }
  } else if (gap <= 1e-6) {
    events.closed_empty = true;
  }
}

}  // namespace tweezers::sim
