#include "sim/node/sim_config.hpp"

#include <cstdio>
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

std::string ms_text(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g ms", ms);
  return buf;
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
  const double age_ms =
      root.number_or("realtime_command_max_age_ms", 50.0, {.min = 0.1, .max = 10000.0});
  c.realtime_command_max_age_ns = static_cast<std::uint64_t>(age_ms * 1e6);
  const double deadline_ms =
      root.number_or("realtime_command_deadline_ms", 20.0, {.min = 0.1, .max = 10000.0});
  c.realtime_command_deadline_ns = static_cast<std::uint64_t>(deadline_ms * 1e6);
  // As the bridge's rule: a command is not followed for longer than it would be accepted.
  if (deadline_ms > age_ms) {
    root.fail("realtime_command_deadline_ms",
              ms_text(deadline_ms) + " is longer than realtime_command_max_age_ms (" +
                  ms_text(age_ms) + ", " + root.where("realtime_command_max_age_ms") +
                  "): the hand would follow a command older than the sim accepts");
  }
  c.world = load_world_params(root.map("world"));
  root.finish();
  return c;
}

}  // namespace tweezers::sim
