#pragma once
// The servo's incarnation (msgs::JointCommand.incarnation): a 64-bit value drawn once at
// start-up, so the bridge tells a restarted servo, whose seq starts again at 1, from a
// backlog of the old one. Drawn from the kernel's entropy mixed with the start time and
// the pid: two servos started in the same nanosecond on one host still differ by pid.
#include <cstdint>

namespace tweezers::servo {

// Never 0 (0 is what an unset field reads as).
std::uint64_t new_incarnation();

}  // namespace tweezers::servo
