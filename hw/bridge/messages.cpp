#include "hw/bridge/messages.hpp"

#include <algorithm>

namespace tweezers::hw::bridge {

// JointCommand's mode is carried as its CommandMode number and handed to the supervisor
// as a protocol::ControlMode number: the two enums must agree.
static_assert(msgs::COMMAND_HOLD == static_cast<int>(protocol::ControlMode::kHold));
static_assert(msgs::COMMAND_VELOCITY == static_cast<int>(protocol::ControlMode::kVelocity));
static_assert(msgs::COMMAND_POSITION == static_cast<int>(protocol::ControlMode::kPosition));

void to_command_input(const msgs::JointCommand& in, safety::CommandInput& out) noexcept {
  out.incarnation = in.incarnation();
  out.seq = in.seq();
  out.stamp_ns = in.trace().command_pub_ns();
  out.model_hash = in.model_hash();
  out.count = in.count();
  // Out of the CommandMode range: -1, which the supervisor rejects (an unsigned value
  // cast to int could wrap into the range).
  out.mode = in.mode() <= msgs::COMMAND_POSITION ? static_cast<int>(in.mode()) : -1;
  const std::size_t n = std::min<std::size_t>(in.count(), protocol::kMaxJoints);
  for (std::size_t i = 0; i < protocol::kMaxJoints; ++i) {
    out.q_d[i] = i < n ? in.q_d()[i] : 0.0;
    out.qdot_d[i] = i < n ? in.qdot_d()[i] : 0.0;
  }
  out.grip_force = in.grip_force();
  out.close = in.close();
}

void to_joint_state(const protocol::StateDatagram& in, std::uint64_t seq, std::uint64_t stamp_ns,
                    const msgs::Trace& last_applied, msgs::JointState& out) noexcept {
  out.last_applied(last_applied);
  out.seq(seq);
  out.stamp_ns(stamp_ns);
  out.model_hash(in.model_hash);
  out.count(in.count);
  for (std::size_t i = 0; i < protocol::kMaxJoints; ++i) {
    out.q()[i] = in.q[i];
    out.qdot()[i] = in.qdot[i];
    out.effort()[i] = in.effort[i];
  }
  out.grip_opening(in.grip_opening);
  out.grip_force(in.grip_force);
  // The controller has no sensor on the tweezers' passive joint.
  out.passive_angle(0.0);
}

}  // namespace tweezers::hw::bridge
