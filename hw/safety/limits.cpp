#include "hw/safety/limits.hpp"

#include <cmath>
#include <stdexcept>

#include "hw/protocol/codec.hpp"

namespace tweezers::hw::safety {

void validate(const Limits& limits) {
  if (limits.joints.empty() || limits.joints.size() > protocol::kMaxJoints) {
    throw std::invalid_argument("hw limits: " + std::to_string(limits.joints.size()) +
                                " joints, expected 1.." + std::to_string(protocol::kMaxJoints));
  }
  if (!std::isfinite(limits.grip_force_max) || limits.grip_force_max <= 0.0) {
    throw std::invalid_argument("hw limits: grip_force_max must be finite and > 0");
  }
  for (const JointLimit& j : limits.joints) {
    const std::string where = "hw limits: joint '" + j.name + "': ";
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper) {
      throw std::invalid_argument(where + "position range must be finite with lower <= upper");
    }
    if (!std::isfinite(j.velocity) || j.velocity <= 0.0) {
      throw std::invalid_argument(where + "velocity limit must be finite and > 0");
    }
    if (!std::isfinite(j.acceleration) || j.acceleration <= 0.0) {
      throw std::invalid_argument(where + "acceleration limit must be finite and > 0");
    }
  }
}

}  // namespace tweezers::hw::safety
