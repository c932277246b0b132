#pragma once
// The shipped sim configuration and its models, for the sim node's parts.
#include <string>

#include "model/tool_params.hpp"
#include "msgs/tweezers.h"
#include "sim/node/sim_config.hpp"
#include "sim/world/world.hpp"
#include "world_fixture.hpp"

namespace tweezers::sim::testing {

struct ShippedSim {
  SimConfig config = load_sim_config(source_dir() + "/config/services/sim.yaml");
  model::RobotModel robot = model::RobotModel::from_urdf_file(config.robot_urdf);
  model::Camera camera = model::Camera::from_yaml_file(config.camera_yaml);
  model::GripModel grip = model::grip_model_from_yaml_file(config.tweezers_yaml);
  World world{robot, camera, grip, config.world};
};

inline msgs::TrialControl trial_start(std::uint64_t id, const std::string& scenario,
                                      std::uint64_t seed) {
  msgs::TrialControl t;
  t.command(msgs::TRIAL_START);
  t.trial_id(id);
  t.scenario(scenario);
  t.seed(seed);
  return t;
}

}  // namespace tweezers::sim::testing
