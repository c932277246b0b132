// hw_bridge.yaml / hw_emulator.yaml: the shipped files load; bad ones are refused with
// the file and key named.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/config.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/emulator/emulator_config.hpp"
#include "tests/hw/child_process.hpp"

namespace tweezers::hw::testing {
namespace {

std::string services() {
  return env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/services/";
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream text;
  text << f.rdbuf();
  return text.str();
}

// A copy of a shipped config in /tmp with one edit (its relative paths made absolute).
class EditedConfig {
 public:
  EditedConfig(const std::string& name, const std::string& from, const std::string& to)
      : path_("/tmp/tweezers_test_hw_" + std::to_string(::getpid()) + "_" + name) {
    std::string text = slurp(services() + name);
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in " + name);
    text.replace(at, from.size(), to);
    const std::string robot = env_or_throw("TWEEZERS_SOURCE_DIR") + "/config/robot/";
    for (auto pos = text.find("../robot/"); pos != std::string::npos;
         pos = text.find("../robot/")) {
      text.replace(pos, 9, robot);
    }
    std::ofstream(path_) << text;
  }
  ~EditedConfig() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

template <class Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(HwConfig, ShippedFilesLoad) {
  const auto b = bridge::BridgeConfig::load(services() + "hw_bridge.yaml");
  EXPECT_EQ(b.safety.period_ns, 1'000'000U);
  EXPECT_EQ(b.safety.command_deadline_ns, 10'000'000U);
  const safety::Limits l = bridge::make_limits(b);
  ASSERT_EQ(l.joints.size(), 11U);
  EXPECT_EQ(l.joints[0].name, "slider");
  EXPECT_DOUBLE_EQ(l.joints[0].acceleration, 40.0);
  EXPECT_DOUBLE_EQ(l.joints[1].acceleration, 2000.0);
  const auto e = emulator::EmulatorConfig::load(services() + "hw_emulator.yaml");
  EXPECT_EQ(e.command_timeout_ns, 20'000'000U);
  EXPECT_NO_THROW(emulator::make_plant(e));
}

TEST(HwConfig, UnknownKeyIsRefusedWithItsName) {
  EditedConfig c("hw_bridge.yaml", "rate_hz: 1000", "rate_hz: 1000\nrate_hzz: 5");
  const std::string what = error_of([&] { bridge::BridgeConfig::load(c.path()); });
  EXPECT_NE(what.find("rate_hzz"), std::string::npos) << what;
  EXPECT_NE(what.find(c.path()), std::string::npos) << what;
}

TEST(HwConfig, OutOfRangeValuesAreRefused) {
  EditedConfig deadline("hw_bridge.yaml", "command_deadline_ms: 10", "command_deadline_ms: -1");
  EXPECT_NE(
      error_of([&] { bridge::BridgeConfig::load(deadline.path()); }).find("command_deadline_ms"),
      std::string::npos);
  EditedConfig drop("hw_emulator.yaml", "drop_fraction: 0.0", "drop_fraction: 1.5");
  EXPECT_NE(error_of([&] { emulator::EmulatorConfig::load(drop.path()); }).find("drop_fraction"),
            std::string::npos);
  EditedConfig retry("hw_bridge.yaml", "retry_max_ms: 500", "retry_max_ms: 1");
  EXPECT_NE(error_of([&] { bridge::BridgeConfig::load(retry.path()); }).find("retry_max"),
            std::string::npos);
}

TEST(HwConfig, ADeadlineLongerThanTheMaxAgeIsRefusedNamingBothKeys) {
  EditedConfig c("hw_bridge.yaml", "command_deadline_ms: 10", "command_deadline_ms: 5000");
  const std::string what = error_of([&] { bridge::BridgeConfig::load(c.path()); });
  EXPECT_NE(what.find(c.path() + ":"), std::string::npos) << what;
  EXPECT_NE(what.find("safety.command_deadline_ms"), std::string::npos) << what;
  EXPECT_NE(what.find("safety.max_command_age_ms"), std::string::npos) << what;
}

TEST(HwConfig, AMaxAgeLongerThanTheControllerWatchdogIsRefusedNamingBothKeys) {
  EditedConfig c("hw_bridge.yaml", "max_command_age_ms: 20", "max_command_age_ms: 50");
  const std::string what = error_of([&] { bridge::BridgeConfig::load(c.path()); });
  EXPECT_NE(what.find(c.path() + ":"), std::string::npos) << what;
  EXPECT_NE(what.find("safety.max_command_age_ms"), std::string::npos) << what;
  EXPECT_NE(what.find("controller.watchdog_ms"), std::string::npos) << what;
  // At the limits both rules hold.
  EditedConfig equal("hw_bridge.yaml", "command_deadline_ms: 10", "command_deadline_ms: 20");
  EXPECT_EQ(bridge::BridgeConfig::load(equal.path()).safety.command_deadline_ns, 20'000'000U);
}

TEST(HwConfig, TheShippedBridgeAgesWithinTheShippedEmulatorWatchdog) {
  const auto b = bridge::BridgeConfig::load(services() + "hw_bridge.yaml");
  const auto e = emulator::EmulatorConfig::load(services() + "hw_emulator.yaml");
  EXPECT_EQ(b.controller_watchdog_ns, e.command_timeout_ns);
  EXPECT_LE(b.safety.max_command_age_ns, e.command_timeout_ns);
}

TEST(HwConfig, AccelerationForAJointThatDoesNotExist) {
  EditedConfig c("hw_bridge.yaml", "  slider: 40.0", "  slider: 40.0\n  elbow: 10.0");
  const auto config = bridge::BridgeConfig::load(c.path());
  const std::string what = error_of([&] { bridge::make_limits(config); });
  EXPECT_NE(what.find("elbow"), std::string::npos) << what;
}

}  // namespace
}  // namespace tweezers::hw::testing
