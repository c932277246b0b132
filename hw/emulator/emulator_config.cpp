#include "hw/emulator/emulator_config.hpp"

#include <filesystem>

#include "common/config.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"

namespace tweezers::hw::emulator {
namespace {

std::string resolve(const common::ConfigMap& map, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? path : (std::filesystem::path(map.directory()) / p).string();
}

}  // namespace

EmulatorConfig EmulatorConfig::load(const std::string& path) {
  return parse(common::ConfigMap::load_file(path));
}

EmulatorConfig EmulatorConfig::parse(const common::ConfigMap& root) {
  EmulatorConfig c;
  c.bind = root.string_or("bind", "127.0.0.1");
  c.port = static_cast<std::uint16_t>(root.integer("port", {.min = 0, .max = 65535}));
  c.urdf = resolve(root, root.string("urdf"));
  c.tweezers = resolve(root, root.string("tweezers"));
  c.command_timeout_ns = static_cast<std::uint64_t>(
      root.number("command_timeout_ms", {.min = 0.0, .max = 10'000.0, .min_exclusive = true}) *
      1e6);
  c.grip_speed = root.number("grip_speed", {.min = 0.0, .max = 100.0, .min_exclusive = true});
  if (const auto faults = root.map_if("faults")) {
    c.faults.drop_fraction = faults->number_or("drop_fraction", 0.0, {.min = 0.0, .max = 1.0});
    c.faults.delay_ns = static_cast<std::uint64_t>(
        faults->number_or("delay_us", 0.0, {.min = 0.0, .max = 1e6}) * 1e3);
    c.faults.silent_after =
        static_cast<std::uint64_t>(faults->integer_or("silent_after", 0, {.min = 0}));
    c.faults.seed = static_cast<std::uint64_t>(faults->integer_or("seed", 1, {.min = 0}));
  }
  root.finish();
  return c;
}

Plant make_plant(const EmulatorConfig& config) {
  const model::RobotModel robot = model::RobotModel::from_urdf_file(config.urdf);
  PlantConfig plant;
  plant.model_hash = robot.model_hash();
  plant.command_timeout_ns = config.command_timeout_ns;
  plant.grip_speed = config.grip_speed;
  for (const model::JointLimit& l : robot.joint_limits()) {
    plant.joints.push_back({l.lower, l.upper, l.velocity});
  }
  return Plant(plant, model::grip_model_from_yaml_file(config.tweezers).spring);
}

}  // namespace tweezers::hw::emulator
