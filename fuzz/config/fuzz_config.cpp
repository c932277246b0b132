// libFuzzer target for the YAML configuration loaders: the bytes are read as each of the
// project's configuration files in turn (common/config.cpp's ConfigMap, then the loader of
// the servo, tracker, sim, monitor, launch files, scenarios, camera, tweezers/grip model,
// frame grabber, hw bridge and hw emulator). Each must accept the text or refuse it with
// ConfigError (naming the file), ModelError or std::invalid_argument: any other exception,
// a crash, a leak or undefined behaviour is a finding. The name given to each text is that
// loader's committed file, so relative paths in it resolve as they would for that file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/launch_spec.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/emulator/emulator_config.hpp"
#include "model/camera.hpp"
#include "model/model_error.hpp"
#include "model/tool_params.hpp"
#include "services/frame_grabber/config.hpp"
#include "services/monitor/config.hpp"
#include "services/servo/config.hpp"
#include "services/tracker/config.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/world/scenario.hpp"

namespace {

using tweezers::common::ConfigMap;

struct Loader {
  const char* file;  // relative to the source tree
  std::function<void(const ConfigMap&)> load;
};

const std::vector<Loader>& loaders() {
  namespace tw = tweezers;
  static const std::vector<Loader> all = {
      {"config/services/servo.yaml", [](const ConfigMap& m) { tw::servo::load_servo_config(m); }},
      {"config/services/tracker.yaml",
       [](const ConfigMap& m) { tw::tracker::parse_tracker_config(m); }},
      {"config/services/sim.yaml", [](const ConfigMap& m) { tw::sim::parse_sim_config(m); }},
      {"config/services/monitor.yaml",
       [](const ConfigMap& m) { tw::monitor::MonitorConfig::parse(m); }},
      {"config/launch/sim.yaml", [](const ConfigMap& m) { tw::launch::parse_launch(m); }},
      {"config/launch/sim-composed.yaml", [](const ConfigMap& m) { tw::launch::parse_launch(m); }},
      {"config/scenarios/upward.yaml",
       [](const ConfigMap& m) { tw::sim::load_scenario(m, "upward"); }},
      {"config/camera/camera.yaml", [](const ConfigMap& m) { tw::model::Camera::from_config(m); }},
      {"config/robot/tweezers.yaml",
       [](const ConfigMap& m) { tw::model::grip_model_from_config(m); }},
      {"config/services/frame_grabber.yaml",
       [](const ConfigMap& m) { tw::frame_grabber::parse_frame_grabber_config(m); }},
      {"config/services/hw_bridge.yaml",
       [](const ConfigMap& m) { tw::hw::bridge::BridgeConfig::parse(m); }},
      {"config/services/hw_emulator.yaml",
       [](const ConfigMap& m) { tw::hw::emulator::EmulatorConfig::parse(m); }},
  };
  return all;
}

[[noreturn]] void finding(const std::string& name, const char* kind, const char* what) {
  std::fprintf(stderr, "fuzz_config: %s: %s escaped: %s\n", name.c_str(), kind, what);
  __builtin_trap();
}

void run(const std::string& text, const Loader& loader) {
  const std::string name = std::string(TWEEZERS_SOURCE_DIR "/") + loader.file;
  try {
    loader.load(ConfigMap::load_string(text, name));
  } catch (const tweezers::common::ConfigError& e) {
    // A configuration error must say which file it is about.
    if (std::string(e.what()).find(name) == std::string::npos) {
      finding(name, "ConfigError without the file name", e.what());
    }
  } catch (const tweezers::model::ModelError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    finding(name, "exception", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const Loader& loader : loaders()) run(text, loader);
  return 0;
}
