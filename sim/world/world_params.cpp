#include "sim/world/world_params.hpp"

namespace tweezers::sim {

WorldParams load_world_params(const common::ConfigMap& m) {
  const common::Bounds positive{.min = 0.0, .min_exclusive = true};
  WorldParams p;
  p.substep_s = m.number("substep_s", {.min = 1e-6, .max = 1e-3});
  p.actuator_time_constant_s = m.number("actuator_time_constant_s", {.min = 0.0, .max = 1.0});
  p.revolute_inertia = m.number("revolute_inertia", positive);
  p.slider_mass = m.number("slider_mass", positive);
  p.position_gain = m.number("position_gain", positive);
  p.initial_grip_force = m.number("initial_grip_force", {.min = 0.0});
  p.squeeze_rate = m.number("squeeze_rate", positive);
  p.table_stiffness = m.number("table_stiffness", positive);
  p.table_damping = m.number("table_damping", {.min = 0.0});
  p.tip_table_friction = m.number("tip_table_friction", {.min = 0.0, .max = 3.0});
  p.flip_speed = m.number("flip_speed", positive);
  p.capture_length = m.number("capture_length", positive);
  p.capture_offset = m.number("capture_offset", {.min = 0.0, .max = 1.0, .min_exclusive = true});
  p.jaw_half_height = m.number("jaw_half_height", positive);
  p.passive_limit = m.number("passive_limit", {.min = 0.0, .max = 3.2, .min_exclusive = true});
  p.grain_friction = m.number("grain_friction", positive);
  p.lost_after_s = m.number("lost_after_s", positive);
  p.rigid_fingers = m.boolean_or("rigid_fingers", false);
  p.command_delay_frames = static_cast<int>(
      m.integer_or("command_delay_frames", 0, {.min = 0, .max = kMaxCommandDelayFrames}));
  m.finish();
  return p;
}

}  // namespace tweezers::sim
