#pragma once
// The fingertip, friction and tweezers-spring parameters of config/robot/tweezers.yaml,
// read once into a GripModel. Masses and geometry are not here: they live in the URDF
// (tool_inertia() reads the tweezers link's inertial), so there is one source for each.
//
//   skin:     { shore_a: 30 | youngs_modulus: 1.1e6, radius: 0.008, thickness: 0.003 }
//   friction: { mu_ts: 0.8, mu_td: 0.6 }
//   spring:   { stiffness: 150, preload: 0.3, max_opening: 0.015 }
#include <string>

#include "model/grip.hpp"
#include "model/robot_model.hpp"

namespace tweezers::common {
class ConfigMap;
}

namespace tweezers::model {

// Throws ConfigError/ModelError naming file, line and key (unknown keys are refused).
GripModel grip_model_from_yaml_file(const std::string& path);
GripModel grip_model_from_config(const common::ConfigMap& map);  // calls map.finish()

// The rigid-body data of the tool link (default "tweezers", the child of the grip joint),
// in its own frame, from the URDF's inertial. Throws ModelError when the link is missing or
// massless.
ToolInertia tool_inertia(const RobotModel& model, const std::string& tool_link = "tweezers");

}  // namespace tweezers::model
