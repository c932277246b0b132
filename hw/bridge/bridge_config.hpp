#pragma once
// config/services/hw_bridge.yaml, read once into validated, immutable values.
#include <cstdint>
#include <map>
#include <string>

#include "hw/safety/limits.hpp"
#include "hw/safety/supervisor.hpp"

namespace tweezers::common {
class ConfigMap;
}

namespace tweezers::hw::bridge {

struct BridgeConfig {
  std::string urdf;  // resolved against the config file's folder
  std::string controller_host;
  std::uint16_t controller_port = 0;
  // The controller's own command timeout (hw/PROTOCOL.md): max_command_age must not
  // exceed it.
  std::uint64_t controller_watchdog_ns = 0;
  std::string local_host;
  std::uint16_t local_port = 0;  // 0 = any free port
  double rate_hz = 1000.0;
  double grip_force_max = 0.0;
  double default_acceleration = 0.0;
  std::map<std::string, double> acceleration;  // per joint name, overrides the default
  safety::SafetyConfig safety;
  // Real-time scheduling of the control loop (runtime::apply_realtime); 0 / -1 / false
  // leave the thread as it is.
  int fifo_priority = 0;
  int cpu = -1;
  bool lock_memory = false;

  // Throws common::ConfigError naming file, line and key.
  static BridgeConfig load(const std::string& path);
  // The same from a map already read (relative paths against root.file()'s folder).
  static BridgeConfig parse(const common::ConfigMap& root);
};

// The limits the supervisor enforces: position and velocity limits and model_hash from
// the URDF (model/), accelerations from the config (URDF has none). Throws
// model::ModelError, or std::invalid_argument for an acceleration naming a joint that
// is not actuated.
safety::Limits make_limits(const BridgeConfig& config);

}  // namespace tweezers::hw::bridge
