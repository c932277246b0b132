#include "hw/safety/supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tweezers::hw::safety {
namespace {

using protocol::ControlMode;

// Clamps v into [lo, hi] and reports whether it had to.
bool clamp_into(double& v, double lo, double hi) noexcept {
  const double c = std::clamp(v, lo, hi);
  const bool changed = c != v;
  v = c;
  return changed;
}

}  // namespace

void validate(const SafetyConfig& c) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("hw safety config: ") + what);
  };
  require(c.period_ns > 0, "period_ns must be > 0");
  require(c.max_command_age_ns > 0, "max_command_age_ns must be > 0");
  require(c.command_deadline_ns >= c.period_ns, "command_deadline_ns must be >= period_ns");
  require(c.reply_timeout_ns >= c.period_ns, "reply_timeout_ns must be >= period_ns");
  require(c.retry_initial_ns > 0, "retry_initial_ns must be > 0");
  require(c.retry_max_ns >= c.retry_initial_ns, "retry_max_ns must be >= retry_initial_ns");
  require(std::isfinite(c.velocity_reject_factor) && c.velocity_reject_factor >= 1.0,
          "velocity_reject_factor must be finite and >= 1");
  require(std::isfinite(c.position_reject_margin) && c.position_reject_margin >= 0.0,
          "position_reject_margin must be finite and >= 0");
}

const char* to_string(Lifecycle l) noexcept {
  switch (l) {
    case Lifecycle::kUnconfigured:
      return "unconfigured";
    case Lifecycle::kConfigured:
      return "configured";
    case Lifecycle::kActive:
      return "active";
    case Lifecycle::kFault:
      return "fault";
  }
  return "unknown";
}

Supervisor::Supervisor(Limits limits, SafetyConfig config)
    : limits_(std::move(limits)), config_(config), count_(0), dt_(0.0) {
  validate(limits_);
  validate(config_);
  count_ = static_cast<std::uint8_t>(limits_.joints.size());
  dt_ = static_cast<double>(config_.period_ns) * 1e-9;
  backoff_ns_ = config_.retry_initial_ns;
}

Event Supervisor::check(const CommandInput& cmd, std::uint64_t now_ns) const noexcept {
  if (estop_) return Event::kIgnoredEstop;
  if (cmd.count != count_) return Event::kRejectedCount;
  if (cmd.model_hash != limits_.model_hash) return Event::kRejectedModelHash;
  if (cmd.mode < 0 || cmd.mode > static_cast<int>(ControlMode::kPosition)) {
    return Event::kRejectedMode;
  }
  if (!std::isfinite(cmd.grip_force)) return Event::kRejectedNonFinite;
  for (std::size_t i = 0; i < count_; ++i) {
    if (!std::isfinite(cmd.q_d[i]) || !std::isfinite(cmd.qdot_d[i])) {
      return Event::kRejectedNonFinite;
    }
  }
  if (cmd.grip_force < 0.0 || cmd.grip_force > limits_.grip_force_max) {
    return Event::kRejectedRange;
  }
  const bool position = cmd.mode == static_cast<int>(ControlMode::kPosition);
  for (std::size_t i = 0; i < count_; ++i) {
    const JointLimit& lim = limits_.joints[i];
    if (std::abs(cmd.qdot_d[i]) > config_.velocity_reject_factor * lim.velocity) {
      return Event::kRejectedRange;
    }
    if (position && (cmd.q_d[i] < lim.lower - config_.position_reject_margin ||
                     cmd.q_d[i] > lim.upper + config_.position_reject_margin)) {
      return Event::kRejectedRange;
    }
  }
  // Differences, not sums: a stamp near 2^64 must not wrap into the past.
  if (cmd.stamp_ns > now_ns) {
    if (cmd.stamp_ns - now_ns > config_.future_tolerance_ns) return Event::kIgnoredFuture;
  } else if (now_ns - cmd.stamp_ns > config_.max_command_age_ns) {
    return Event::kIgnoredStale;
  }
  return order(cmd);
}

Event Supervisor::order(const CommandInput& cmd) const noexcept {
  if (!any_seq_) return Event::kAccepted;
  if (cmd.incarnation != incarnation_) return Event::kNewIncarnation;
  if (cmd.seq > last_seq_) return Event::kAccepted;
  // Not newer by seq: a duplicate or a late one while a command is live; but once the
  // bridge holds for want of a command, a command stamped after the last one accepted
  // is the writer going on, whatever seq an earlier sample claimed.
  if (!have_target_ && cmd.stamp_ns > last_stamp_ns_) return Event::kSeqResync;
  return Event::kIgnoredOutOfOrder;
}

Event Supervisor::submit(const CommandInput& cmd, std::uint64_t now_ns) noexcept {
  Event verdict = check(cmd, now_ns);
  if (verdict == Event::kNewIncarnation || verdict == Event::kSeqResync) {
    counters_.add(verdict);
    // A new writer starts from a hold: it knows nothing of the old one's motion. When the
    // old one's commands have already run out, the bridge holds already.
    if (verdict == Event::kNewIncarnation && have_target_) incarnation_hold_ = true;
    verdict = Event::kAccepted;
  }
  counters_.add(verdict);
  if (verdict == Event::kAccepted) {
    target_ = cmd;
    target_rx_ns_ = now_ns;
    have_target_ = true;
    deadline_holding_ = false;
    any_seq_ = true;
    incarnation_ = cmd.incarnation;
    last_seq_ = cmd.seq;
    last_stamp_ns_ = cmd.stamp_ns;
  }
  return verdict;
}

bool Supervisor::on_state(const protocol::StateDatagram& state, std::uint64_t now_ns) noexcept {
  if (state.count != count_ || state.model_hash != limits_.model_hash) {
    counters_.add(Event::kStateRejected);
    return false;
  }
  for (std::size_t i = 0; i < count_; ++i) q_meas_[i] = state.q[i];
  last_reply_ns_ = now_ns;
  started_ = true;
  if (life_ == Lifecycle::kUnconfigured || life_ == Lifecycle::kFault) {
    if (life_ == Lifecycle::kFault) counters_.add(Event::kControllerRecovered);
    life_ = Lifecycle::kConfigured;
    backoff_ns_ = config_.retry_initial_ns;
  }
  return true;
}

void Supervisor::engage_estop() noexcept {
  if (!estop_) counters_.add(Event::kEstopEngaged);
  estop_ = true;
  have_target_ = false;
}

bool Supervisor::rearm() noexcept {
  if (!estop_) return false;
  estop_ = false;
  have_target_ = false;
  counters_.add(Event::kEstopRearmed);
  return true;
}

bool Supervisor::activate() noexcept {
  if (life_ != Lifecycle::kConfigured) return false;
  life_ = Lifecycle::kActive;
  return true;
}

bool Supervisor::deactivate() noexcept {
  if (life_ != Lifecycle::kActive) return false;
  life_ = Lifecycle::kConfigured;
  return true;
}

void Supervisor::enter_fault(std::uint64_t now_ns) noexcept {
  life_ = Lifecycle::kFault;
  counters_.add(Event::kControllerSilent);
  next_probe_ns_ = now_ns;
  backoff_ns_ = config_.retry_initial_ns;
}

void Supervisor::hold(TickOutput& out) noexcept {
  out.cmd.mode = ControlMode::kHold;
  for (std::size_t i = 0; i < count_; ++i) {
    out.cmd.q_d[i] = q_meas_[i];
    out.cmd.qdot_d[i] = 0.0;
  }
  // A stop keeps the grip as it was: opening the tweezers would drop the grain.
  out.cmd.grip_force = grip_force_;
  if (close_) out.cmd.flags |= protocol::kFlagClose;
  out.source_seq = 0;
  v_prev_.fill(0.0);
  q_ref_valid_ = false;
  holding_ = true;
}

void Supervisor::forward(TickOutput& out) noexcept {
  const int mode = target_.mode;
  if (mode == static_cast<int>(ControlMode::kHold)) {
    grip_force_ = target_.grip_force;
    close_ = target_.close;
    hold(out);
    out.source_seq = target_.seq;
    return;
  }
  const bool position = mode == static_cast<int>(ControlMode::kPosition);
  if (position && !q_ref_valid_) {
    q_ref_ = q_meas_;
    q_ref_valid_ = true;
  }
  bool clamped_pos = false;
  bool clamped_vel = false;
  bool clamped_acc = false;
  for (std::size_t i = 0; i < count_; ++i) {
    const JointLimit& lim = limits_.joints[i];
    double v = target_.qdot_d[i];
    if (position) {
      double goal = target_.q_d[i];
      clamped_pos |= clamp_into(goal, lim.lower, lim.upper);
      v = (goal - q_ref_[i]) / dt_;
    }
    clamped_vel |= clamp_into(v, -lim.velocity, lim.velocity);
    const double dv = lim.acceleration * dt_;
    clamped_acc |= clamp_into(v, v_prev_[i] - dv, v_prev_[i] + dv);
    // The position guard wins over the acceleration limit: the joint must not leave
    // its range. The measured q lags by one round trip, which the controller's own
    // limit covers.
    const double base = position ? q_ref_[i] : q_meas_[i];
    const double lo = std::max(-lim.velocity, (lim.lower - base) / dt_);
    const double hi = std::min(lim.velocity, (lim.upper - base) / dt_);
    if (lo <= hi) clamped_pos |= clamp_into(v, lo, hi);
    v_prev_[i] = v;
    if (position) q_ref_[i] = std::clamp(q_ref_[i] + v * dt_, lim.lower, lim.upper);
    out.cmd.q_d[i] = position ? q_ref_[i] : std::clamp(base + v * dt_, lim.lower, lim.upper);
    out.cmd.qdot_d[i] = v;
  }
  if (clamped_pos) counters_.add(Event::kClampedPosition);
  if (clamped_vel) counters_.add(Event::kClampedVelocity);
  if (clamped_acc) counters_.add(Event::kClampedAcceleration);
  out.cmd.mode = position ? ControlMode::kPosition : ControlMode::kVelocity;
  grip_force_ = target_.grip_force;
  close_ = target_.close;
  out.cmd.grip_force = grip_force_;
  if (close_) out.cmd.flags |= protocol::kFlagClose;
  out.source_seq = target_.seq;
  holding_ = false;
}

TickOutput Supervisor::tick(std::uint64_t now_ns) noexcept {
  if (!started_) {
    // The reply timeout runs from the first tick: a controller that never answers is
    // reported like one that fell silent.
    started_ = true;
    last_reply_ns_ = now_ns;
    next_probe_ns_ = now_ns;
  }
  if (life_ != Lifecycle::kFault && now_ns > last_reply_ns_ + config_.reply_timeout_ns) {
    enter_fault(now_ns);
  }
  if (life_ == Lifecycle::kConfigured && config_.auto_activate) life_ = Lifecycle::kActive;

  TickOutput out;
  out.cmd.count = count_;
  out.cmd.model_hash = limits_.model_hash;
  out.cmd.flags = estop_ ? protocol::kFlagEstop : 0;

  switch (life_) {
    case Lifecycle::kUnconfigured:
    case Lifecycle::kFault:
      hold(out);
      if (now_ns >= next_probe_ns_) {
        out.send = true;
        counters_.add(Event::kProbeSent);
        next_probe_ns_ = now_ns + backoff_ns_;
        if (life_ == Lifecycle::kFault) {
          backoff_ns_ = std::min(backoff_ns_ * 2, config_.retry_max_ns);
        }
      }
      return out;
    case Lifecycle::kConfigured:
      hold(out);
      out.send = true;
      return out;
    case Lifecycle::kActive:
      break;
  }
  out.send = true;
  if (estop_ || !have_target_ || std::exchange(incarnation_hold_, false)) {
    hold(out);
    return out;
  }
  if (now_ns > target_rx_ns_ + config_.command_deadline_ns) {
    if (!deadline_holding_) counters_.add(Event::kDeadlineHold);
    deadline_holding_ = true;
    have_target_ = false;
    hold(out);
    return out;
  }
  forward(out);
  return out;
}

}  // namespace tweezers::hw::safety
