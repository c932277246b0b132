#pragma once
// Conversions between the DDS messages and the bridge's plain data, so the node stays
// a shell and the mapping is tested without DDS. noexcept and allocation-free.
#include <cstdint>

#include "hw/protocol/codec.hpp"
#include "hw/safety/supervisor.hpp"
#include "msgs/tweezers.h"

namespace tweezers::hw::bridge {

// hand/joint_command -> what the supervisor validates. The stamp whose age is checked is
// trace.command_pub_ns (when the servo wrote it). A count above 16 is passed through as
// is for the supervisor to reject (values past 16 are not read).
void to_command_input(const msgs::JointCommand& in, safety::CommandInput& out) noexcept;

// A controller state -> hand/joint_state. stamp_ns is when the state arrived (this host's
// clock); last_applied is the trace of the command last sent to the controller.
void to_joint_state(const protocol::StateDatagram& in, std::uint64_t seq, std::uint64_t stamp_ns,
                    const msgs::Trace& last_applied, msgs::JointState& out) noexcept;

}  // namespace tweezers::hw::bridge
