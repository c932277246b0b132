#include "sim/node/sim_config.hpp"

#include <filesystem>

namespace tweezers::sim {

namespace {

std::string resolve(const common::ConfigMap& m, const std::string& key, bool directory) {
  std::filesystem::path p = m.string(key);
  if (p.is_relative()) p = std::filesystem::path(m.directory()) / p;
  const bool ok =
      directory ? std::filesystem::is_directory(p) : std::filesystem::is_regular_file(p);
  if (!ok) m.fail(key, "no " + std::string(directory ? "folder " : "file ") + p.string());
  return p.lexically_normal().string();
}

}  // namespace

SimConfig load_sim_config(const std::string& path) {
  return parse_sim_config(common::ConfigMap::load_file(path));
}

SimConfig parse_sim_config(const common::ConfigMap& root) {
  SimConfig c;
  c.robot_urdf = resolve(root, "robot_urdf", false);
  c.camera_yaml = resolve(root, "camera_yaml", false);
  c.tweezers_yaml = resolve(root, "tweezers_yaml", false);
  c.scenario_dir = resolve(root, "scenario_dir", true);
  c.lockstep = root.choice("mode", {"lockstep", "realtime"}) == "lockstep";
  c.lockstep_timeout_ns = static_cast<std::uint64_t>(
      root.number("lockstep_timeout_ms", {.min = 0.1, .max = 10000.0}) * 1e6);
  c.servo_ready_timeout_ns = static_cast<std::uint64_t>(
      root.number("servo_ready_timeout_ms", {.min = 1.0, .max = 60000.0}) * 1e6);
  c.realtime_command_max_age_ns = static_cast<std::uint64_t>(
      root.number_or("realtime_command_max_age_ms", 50.0, {.min = 0.1, .max = 10000.0}) * 1e6);
  c.world = load_world_params(root.map("world"));
  root.finish();
  return c;
}

}  // namespace tweezers::sim
