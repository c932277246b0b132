#pragma once
// config/services/hw_emulator.yaml, read once and validated (errors name file, line, key).
#include <cstdint>
#include <string>

#include "common/config.hpp"
#include "hw/emulator/plant.hpp"
#include "hw/emulator/server.hpp"

namespace tweezers::hw::emulator {

struct EmulatorConfig {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 0;
  std::string urdf;      // resolved against the config file's folder
  std::string tweezers;  // config/robot/tweezers.yaml: the tweezers spring
  std::uint64_t command_timeout_ns = 0;
  double grip_speed = 0.0;
  FaultConfig faults;

  // Throws common::ConfigError.
  static EmulatorConfig load(const std::string& path);
  // The same from a map already read (relative paths against root.file()'s folder).
  static EmulatorConfig parse(const common::ConfigMap& root);
};

// The plant for a config: joint limits and model_hash from the URDF (model/), the spring
// from tweezers.yaml. Throws model::ModelError / common::ConfigError.
Plant make_plant(const EmulatorConfig& config);

}  // namespace tweezers::hw::emulator
