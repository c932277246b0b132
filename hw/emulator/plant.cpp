#include "hw/emulator/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tweezers::hw::emulator {

using protocol::ControlMode;

Plant::Plant(PlantConfig config, model::TweezersSpring spring)
    : config_(std::move(config)), spring_(spring) {
  if (config_.joints.empty() || config_.joints.size() > protocol::kMaxJoints) {
    throw std::invalid_argument("emulator: " + std::to_string(config_.joints.size()) +
                                " joints, expected 1..16");
  }
  for (std::size_t i = 0; i < config_.joints.size(); ++i) {
    const PlantJoint& j = config_.joints[i];
    if (!(j.lower <= j.upper) || !(j.velocity > 0.0) || !std::isfinite(j.velocity)) {
      throw std::invalid_argument("emulator: joint " + std::to_string(i) +
                                  ": needs lower <= upper and a finite velocity limit > 0");
    }
    q_[i] = std::clamp(0.0, j.lower, j.upper);
  }
  if (!(config_.grip_speed > 0.0)) throw std::invalid_argument("emulator: grip_speed must be > 0");
  count_ = static_cast<std::uint8_t>(config_.joints.size());
  gap_ = spring_.max_opening();
}

bool Plant::holding() const noexcept {
  return !have_cmd_ || watchdog_ || (cmd_.flags & protocol::kFlagEstop) != 0 ||
         cmd_.mode == ControlMode::kHold;
}

void Plant::step(double dt) noexcept {
  const bool hold = holding();
  at_limit_ = false;
  for (std::size_t i = 0; i < count_; ++i) {
    const PlantJoint& j = config_.joints[i];
    double v = 0.0;
    if (!hold) {
      v = cmd_.mode == ControlMode::kPosition ? (cmd_.q_d[i] - q_[i]) / dt : cmd_.qdot_d[i];
      v = std::clamp(v, -j.velocity, j.velocity);
    }
    double next = q_[i] + v * dt;
    if (next >= j.upper || next <= j.lower) {
      next = std::clamp(next, j.lower, j.upper);
      if (v != 0.0) at_limit_ = true;
      v = (next - q_[i]) / dt;
    }
    q_[i] = next;
    qdot_[i] = v;
  }
  const double squeeze =
      !have_cmd_
          ? 0.0
          : ((cmd_.flags & protocol::kFlagClose) != 0 ? spring_.closed_force() : cmd_.grip_force);
  const double target = spring_.opening(squeeze);
  const double max_step = config_.grip_speed * dt;
  gap_ += std::clamp(target - gap_, -max_step, max_step);
}

void Plant::advance(std::uint64_t now_ns) noexcept {
  if (last_ns_ == 0 || now_ns <= last_ns_) {
    if (last_ns_ == 0) last_ns_ = now_ns;
    return;
  }
  // A long gap (the emulator was paused) is not integrated as one giant step.
  std::uint64_t remaining = std::min<std::uint64_t>(now_ns - last_ns_, 100'000'000);
  while (remaining > 0) {
    const std::uint64_t sub = std::min<std::uint64_t>(remaining, 1'000'000);
    if (have_cmd_ && last_ns_ > last_cmd_ns_ + config_.command_timeout_ns) watchdog_ = true;
    step(static_cast<double>(sub) * 1e-9);
    last_ns_ += sub;
    remaining -= sub;
  }
  last_ns_ = now_ns;
}

bool Plant::apply(const protocol::CommandDatagram& cmd, std::uint64_t now_ns) noexcept {
  advance(now_ns);
  if (cmd.count != count_ || cmd.model_hash != config_.model_hash) return false;
  cmd_ = cmd;
  have_cmd_ = true;
  watchdog_ = false;
  last_cmd_ns_ = now_ns;
  return true;
}

std::uint8_t Plant::status() const noexcept {
  std::uint8_t s = 0;
  if (watchdog_ && have_cmd_) s |= protocol::kStatusWatchdogHold;
  if (have_cmd_ && (cmd_.flags & protocol::kFlagEstop) != 0) s |= protocol::kStatusEstop;
  if (at_limit_) s |= protocol::kStatusAtLimit;
  return s;
}

void Plant::fill_state(protocol::StateDatagram& out) const noexcept {
  out.model_hash = config_.model_hash;
  out.count = count_;
  out.mode = mode();
  out.status = status();
  out.echo_seq = cmd_.seq;
  out.echo_stamp_ns = cmd_.stamp_ns;
  out.grip_opening = gap_;
  const double squeeze =
      (cmd_.flags & protocol::kFlagClose) != 0 ? spring_.closed_force() : cmd_.grip_force;
  out.grip_force = have_cmd_ ? squeeze : 0.0;
  for (std::size_t i = 0; i < protocol::kMaxJoints; ++i) {
    out.q[i] = i < count_ ? q_[i] : 0.0;
    out.qdot[i] = i < count_ ? qdot_[i] : 0.0;
    out.effort[i] = 0.0;
  }
}

}  // namespace tweezers::hw::emulator
