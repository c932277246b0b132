#pragma once
// The simulator's physical constants that are neither the robot's (URDF, tweezers.yaml)
// nor a scenario's: actuator response, the table contact, the closing and the capture
// rules. Read once from the `world:` map of config/services/sim.yaml.
#include "common/config.hpp"

namespace tweezers::sim {

struct WorldParams {
  double substep_s = 1e-4;  // physics step; a frame is 1/fps of them
  double actuator_time_constant_s = 0.003;
  double revolute_inertia = 2e-4;   // reflected inertia of a hand joint [kg m^2]
  double slider_mass = 2.5;         // moving mass on the slider [kg]
  double position_gain = 50.0;      // [1/s] for COMMAND_POSITION: qdot = k (q_d - q)
  double initial_grip_force = 1.0;  // squeeze before the first command [N]
  double squeeze_rate = 60.0;       // fastest change of the thumbs' squeeze [N/s]
  double table_stiffness = 3000.0;  // tip-table penalty contact [N/m]
  double table_damping = 4.0;       // [N s/m]
  double tip_table_friction = 0.3;  // tweezers tip sliding on the table
  double flip_speed = 0.3;  // grain-to-tips speed at touch above which it is knocked away [m/s]
  double capture_length = 0.012;    // jaw length behind the tip point that can hold the grain [m]
  double capture_offset = 0.6;      // grain centre within this many radii of the jaw line
  double jaw_half_height = 0.0025;  // half the arms' height in the side view [m]
  double passive_limit = 1.0;       // |grip_angle| stop [rad]
  double grain_friction = 0.5;      // grain on the tips' inner faces
  double lost_after_s = 0.02;       // a grain out of view this long after being seen is gone
  // Studies of the world against the servo's belief (services/study). Optional, off by
  // default: a finger whose contact cannot turn (no passive joint; translational slip
  // stays), and whole frames by which each command is applied later than it arrives.
  bool rigid_fingers = false;
  int command_delay_frames = 0;  // 0..kMaxCommandDelayFrames
};

inline constexpr int kMaxCommandDelayFrames = 8;

// Reads every key above (all required, so the file documents the running values, but
// rigid_fingers and command_delay_frames) and finishes the map.
WorldParams load_world_params(const common::ConfigMap& world);

}  // namespace tweezers::sim
