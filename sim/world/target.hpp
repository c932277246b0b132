#pragma once
// The grain: a small sphere in flight (a parabola under gravity) or on the table
// (sliding toward the hand with friction, case i of the paper). Air drag is left out:
// for a 5 mm plastic sphere at 2 m/s it is under 2 % of the weight.
#include <Eigen/Core>

namespace tweezers::sim {

struct TargetParams {
  double radius = 0.005;        // [m]
  double mass = 5.5e-4;         // [kg]
  double gravity = 9.81;        // [m/s^2], acting along -z
  bool table = true;            // a table surface at z = 0 that the grain lands and rests on
  double table_friction = 0.0;  // effective coefficient of the grain's motion on the table
  double restitution = 0.3;     // grain-table bounce
  double rest_speed = 0.05;     // [m/s] a bounce slower than this lands the grain
};

struct TargetState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool on_table = false;
};

// Advances a free grain (not held by the tips) by dt. Flight is integrated exactly
// (constant acceleration), so apex and flight time match the closed form to rounding;
// on the table the friction deceleration stops at zero speed instead of reversing it.
void step_target(const TargetParams& params, TargetState& state, double dt) noexcept;

// Kinetic plus potential energy (zero at z = 0) [J].
double target_energy(const TargetParams& params, const TargetState& state) noexcept;

}  // namespace tweezers::sim
