#include "hw/bridge/bridge_config.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/config.hpp"
#include "model/robot_model.hpp"

namespace tweezers::hw::bridge {
namespace {

std::uint64_t ms_to_ns(double ms) {
  return static_cast<std::uint64_t>(std::llround(ms * 1e6));
}

std::uint16_t port(const common::ConfigMap& map, const std::string& key) {
  return static_cast<std::uint16_t>(map.integer(key, {.min = 0, .max = 65535}));
}

std::string ms_text(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g ms", ms);
  return buf;
}

// The safety timing across keys (hw/safety/README.md): a command is held no longer than
// it would be accepted, and accepted no longer than the controller tolerates silence,
// else the bridge's forwarding hides a dead servo from the controller's own watchdog.
void check_timing(const common::ConfigMap& timing, const common::ConfigMap& controller,
                  double deadline_ms, double age_ms, double watchdog_ms) {
  if (deadline_ms > age_ms) {
    timing.fail("command_deadline_ms",
                ms_text(deadline_ms) + " is longer than safety.max_command_age_ms (" +
                    ms_text(age_ms) + ", " + timing.where("max_command_age_ms") +
                    "): the bridge would keep forwarding a command older than it accepts");
  }
  if (age_ms > watchdog_ms) {
    timing.fail("max_command_age_ms",
                ms_text(age_ms) + " is longer than controller.watchdog_ms (" +
                    ms_text(watchdog_ms) + ", " + controller.where("watchdog_ms") +
                    "): the bridge would forward commands the controller's watchdog "
                    "already holds for");
  }
}

}  // namespace

BridgeConfig BridgeConfig::load(const std::string& path) {
  return parse(common::ConfigMap::load_file(path));
}

BridgeConfig BridgeConfig::parse(const common::ConfigMap& root) {
  BridgeConfig c;
  const std::filesystem::path urdf(root.string("urdf"));
  c.urdf = urdf.is_absolute() ? urdf.string()
                              : (std::filesystem::path(root.directory()) / urdf).string();
  const common::ConfigMap controller = root.map("controller");
  c.controller_host = controller.string("host");
  c.controller_port = port(controller, "port");
  if (c.controller_port == 0) root.fail("controller.port", "must be 1..65535");
  const double watchdog_ms =
      controller.number("watchdog_ms", {.min = 0.0, .max = 60'000.0, .min_exclusive = true});
  c.controller_watchdog_ns = ms_to_ns(watchdog_ms);
  const common::ConfigMap local = root.map("local");
  c.local_host = local.string("host");
  c.local_port = port(local, "port");
  c.rate_hz = root.number("rate_hz", {.min = 1.0, .max = 10'000.0});
  c.grip_force_max =
      root.number("grip_force_max", {.min = 0.0, .max = 1000.0, .min_exclusive = true});
  const common::ConfigMap accel = root.map("acceleration");
  const common::Bounds positive{.min = 0.0, .max = 1e6, .min_exclusive = true};
  c.default_acceleration = accel.number("default", positive);
  for (const std::string& name : accel.keys()) {
    if (name != "default") c.acceleration[name] = accel.number(name, positive);
  }
  const common::ConfigMap s = root.map("safety");
  const common::Bounds ms{.min = 0.0, .max = 60'000.0, .min_exclusive = true};
  c.safety.period_ns = static_cast<std::uint64_t>(std::llround(1e9 / c.rate_hz));
  const double age_ms = s.number("max_command_age_ms", ms);
  c.safety.max_command_age_ns = ms_to_ns(age_ms);
  c.safety.future_tolerance_ns =
      ms_to_ns(s.number("future_tolerance_ms", {.min = 0.0, .max = 60'000.0}));
  const double deadline_ms = s.number("command_deadline_ms", ms);
  c.safety.command_deadline_ns = ms_to_ns(deadline_ms);
  check_timing(s, controller, deadline_ms, age_ms, watchdog_ms);
  c.safety.reply_timeout_ns = ms_to_ns(s.number("reply_timeout_ms", ms));
  c.safety.retry_initial_ns = ms_to_ns(s.number("retry_initial_ms", ms));
  c.safety.retry_max_ns = ms_to_ns(s.number("retry_max_ms", ms));
  c.safety.velocity_reject_factor = s.number("velocity_reject_factor", {.min = 1.0, .max = 100.0});
  c.safety.position_reject_margin = s.number("position_reject_margin", {.min = 0.0, .max = 10.0});
  c.safety.auto_activate = s.boolean("auto_activate");
  try {
    safety::validate(c.safety);
  } catch (const std::invalid_argument& e) {
    root.fail("safety", e.what());
  }
  if (const auto rt = root.map_if("realtime")) {
    c.fifo_priority = static_cast<int>(rt->integer_or("fifo_priority", 0, {.min = 0, .max = 99}));
    c.cpu = static_cast<int>(rt->integer_or("cpu", -1, {.min = -1, .max = 1023}));
    c.lock_memory = rt->boolean_or("lock_memory", false);
  }
  root.finish();
  return c;
}

safety::Limits make_limits(const BridgeConfig& config) {
  const model::RobotModel robot = model::RobotModel::from_urdf_file(config.urdf);
  safety::Limits limits;
  limits.model_hash = robot.model_hash();
  limits.grip_force_max = config.grip_force_max;
  for (const auto& [name, value] : config.acceleration) {
    if (!robot.find_actuated(name)) {
      throw std::invalid_argument("hw bridge config: acceleration." + name +
                                  ": not an actuated joint of " + config.urdf);
    }
  }
  for (const model::JointLimit& l : robot.joint_limits()) {
    const auto it = config.acceleration.find(l.name);
    const double a = it == config.acceleration.end() ? config.default_acceleration : it->second;
    limits.joints.push_back({l.name, l.lower, l.upper, l.velocity, a});
  }
  safety::validate(limits);
  return limits;
}

}  // namespace tweezers::hw::bridge
