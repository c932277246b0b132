#pragma once
// config/services/sim.yaml, validated once: where the robot, camera, tweezers and
// scenario files are (relative paths are relative to the YAML file), how the node runs,
// and the world's physical constants.
#include <cstdint>
#include <string>

#include "common/config.hpp"
#include "sim/world/world_params.hpp"

namespace tweezers::sim {

struct SimConfig {
  std::string robot_urdf;
  std::string camera_yaml;
  std::string tweezers_yaml;
  std::string scenario_dir;
  bool lockstep = true;
  std::uint64_t lockstep_timeout_ns = 50'000'000;
  std::uint64_t servo_ready_timeout_ns = 500'000'000;
  // Real time: a command written longer ago than this is not applied (counted stale).
  std::uint64_t realtime_command_max_age_ns = 50'000'000;
  // Real time: no command applied for this long holds the hand (<= the max age).
  std::uint64_t realtime_command_deadline_ns = 20'000'000;
  WorldParams world;
};

// Errors are common::ConfigError naming file, line and key.
SimConfig load_sim_config(const std::string& path);
// The same from a map already read (relative paths against root.file()'s folder).
SimConfig parse_sim_config(const common::ConfigMap& root);

}  // namespace tweezers::sim
