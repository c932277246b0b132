#pragma once
// What the safety layer holds commands to, as plain validated data. The bridge fills it
// from model/ (the URDF's actuated joints, in order) and its own config, once.
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::hw::safety {

struct JointLimit {
  std::string name;
  double lower = 0.0;  // [rad] or [m]
  double upper = 0.0;
  double velocity = 0.0;      // > 0, [rad/s] or [m/s]
  double acceleration = 0.0;  // > 0
};

struct Limits {
  std::vector<JointLimit> joints;  // actuated-joint order; 1..16 joints
  std::uint32_t model_hash = 0;
  double grip_force_max = 0.0;  // [N], > 0
};

// Throws std::invalid_argument naming the joint and the field when a limit is not
// finite, lower > upper, a velocity or acceleration is not > 0, or the count is 0 or
// above 16, so a bad table is refused at start-up instead of in the loop.
void validate(const Limits& limits);

}  // namespace tweezers::hw::safety
