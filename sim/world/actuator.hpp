#pragma once
// The hand's joints (and the slider): each follows its commanded velocity through a
// first-order response, clipped to the URDF's velocity limit and to the acceleration the
// effort limit can give the joint's reflected inertia, and stopped at its position limits.
#include <span>

namespace tweezers::sim {

struct ActuatorLimit {
  double lower = 0.0;  // [rad] or [m]
  double upper = 0.0;
  double velocity = 0.0;  // [rad/s] or [m/s]
  double accel = 0.0;     // effort / reflected inertia [rad/s^2] or [m/s^2]
};

// One step of dt for every joint. qdot_cmd is clipped to the velocity limit; the
// response qdot' = (qdot_cmd - qdot) / tau is clipped to the acceleration limit.
// Returns the number of joints whose command was clipped (saturated).
int step_actuators(std::span<const ActuatorLimit> limits, double time_constant_s,
                   std::span<const double> qdot_cmd, std::span<double> q, std::span<double> qdot,
                   double dt) noexcept;

}  // namespace tweezers::sim
