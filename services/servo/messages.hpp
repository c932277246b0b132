#pragma once
// Copies between the DDS messages (idl/tweezers.idl) and the servo's plain data, so the
// node stays a thin shell and the control step never sees a DDS type.
#include <cstdint>

#include "msgs/tweezers.h"
#include "services/servo/types.hpp"

namespace tweezers::servo {

FeaturesIn from_msg(const msgs::Features& m) noexcept;
// count is clamped to kMaxJoints (the reader already refuses larger counts).
JointStateIn from_msg(const msgs::JointState& m) noexcept;

// The command for features `trace`: the trace is copied and command_pub_ns set to now.
void to_msg(const CommandOut& c, const msgs::Trace& trace, std::uint64_t seq,
            std::uint32_t model_hash, std::uint64_t now_ns, msgs::JointCommand& m) noexcept;
// reason is copied into a fixed-capacity string: the node's one copy per cycle.
void to_msg(const StatusOut& s, const msgs::Trace& trace, std::uint64_t trial_id,
            std::uint64_t now_ns, msgs::ServoStatus& m);

}  // namespace tweezers::servo
