#pragma once
// The grip force commanded per phase (Sec. III-A), from model/'s contact analysis and the
// loads the tool carries, computed once at start-up:
//   air    soft-finger contact under the tool's weight and the largest in-air grip
//          acceleration, below the tweezers' preload so the tips stay open;
//   plane  soft-finger before touchdown (weight and the approach acceleration) but point
//          contact once the table pushes on the tip (the passive joint turns, absorbing
//          the impact; the tip then slides), below the preload;
//   close  just past the force that closes the tips (by the margin), within what the
//          skin can take (Eq. 6).
// air sits at the top of its window (the servo's acceleration limit spends the held
// moment), plane in the middle of its window, after a relative margin is taken off
// both ends; an empty window is a start-up error naming the loads, not a guess.
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "model/grip.hpp"
#include "services/servo/config.hpp"

namespace tweezers::servo {

class GripError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where the tool is when the loads are evaluated (the home posture).
struct ToolGeometry {
  model::ToolInertia inertia;
  Eigen::Isometry3d world_from_tool = Eigen::Isometry3d::Identity();
  Eigen::Vector3d grip_axis = Eigen::Vector3d::UnitY();  // world
  Eigen::Vector3d tip_point = Eigen::Vector3d::Zero();   // world
};

struct GripLoads {
  model::ToolLoad air;        // weight + air_accel in the worst direction
  model::ToolLoad plane_air;  // weight + plane_accel, before touchdown
  model::ToolLoad touchdown;  // weight + table reaction touch_force at the tip
};

struct GripForces {
  double air = 0.0;
  double plane = 0.0;
  double close = 0.0;
  GripLoads loads;
};

GripLoads grip_loads(const ToolGeometry& tool, const GripParams& p) noexcept;
// Throws GripError when a window is empty.
GripForces grip_forces(const model::GripModel& grip, const ToolGeometry& tool, const GripParams& p);

}  // namespace tweezers::servo
