#include "services/study/config_tree.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "common/config.hpp"
#include "services/servo/config.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/world/scenario.hpp"

namespace fs = std::filesystem;
namespace ts = tweezers::study;

namespace {

class ConfigTree : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* src = std::getenv("TWEEZERS_SOURCE_DIR");
    if (!src) GTEST_SKIP() << "needs TWEEZERS_SOURCE_DIR (set by ctest)";
    launch_ = std::string(src) + "/config/launch/sim.yaml";
    out_ = fs::temp_directory_path() / ("study_tree_" + std::to_string(::getpid()));
  }
  void TearDown() override {
    std::error_code ec;
    if (!out_.empty()) fs::remove_all(out_, ec);
  }
  static ts::Override ov(const std::string& key, const std::string& yaml) {
    return {key, YAML::Load(yaml), "s.yaml:7"};
  }
  std::string write(const std::vector<ts::Override>& o) {
    return ts::write_config_tree(launch_, out_.string(), o, {"plane_slide", "upward"});
  }
  std::string error_of(const std::vector<ts::Override>& o) {
    try {
      write(o);
    } catch (const tweezers::common::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::string launch_;
  fs::path out_;
};

}  // namespace

TEST_F(ConfigTree, OverridesLandInTheirFilesAndTheLoadersAcceptThem) {
  const std::string launch =
      write({ov("servo.plane.a", "0"), ov("sim.world.flip_speed", "0.25"),
             ov("belief.camera.fx", "2488.5"), ov("world.tool.skin.shore_a", "50"),
             ov("scenario.camera.noise_sigma", "[2.0, 4.0]")});
  EXPECT_EQ(launch, (out_ / "launch/sim.yaml").string());
  ASSERT_TRUE(fs::exists(launch));
  // The real loaders read the copies: overrides are where they belong, nothing else moved.
  const auto servo =
      tweezers::servo::load_servo_config_file((out_ / "services/servo.yaml").string());
  (void)servo;
  const auto sim = tweezers::sim::load_sim_config((out_ / "services/sim.yaml").string());
  EXPECT_DOUBLE_EQ(sim.world.flip_speed, 0.25);
  EXPECT_EQ(fs::path(sim.camera_yaml).filename(), "world_camera.yaml");
  EXPECT_EQ(fs::path(sim.tweezers_yaml).filename(), "world_tweezers.yaml");
  EXPECT_EQ(YAML::LoadFile((out_ / "services/servo.yaml").string())["plane"]["a"].as<double>(),
            0.0);
  EXPECT_EQ(YAML::LoadFile((out_ / "camera/camera.yaml").string())["fx"].as<double>(), 2488.5);
  EXPECT_EQ(YAML::LoadFile((out_ / "camera/world_camera.yaml").string())["fx"].as<double>(),
            2370.0);
  EXPECT_EQ(
      YAML::LoadFile((out_ / "robot/world_tweezers.yaml").string())["skin"]["shore_a"].as<double>(),
      50.0);
  EXPECT_EQ(YAML::LoadFile((out_ / "robot/tweezers.yaml").string())["skin"]["shore_a"].as<double>(),
            30.0);
  for (const char* s : {"plane_slide", "upward"}) {
    const auto sc = tweezers::sim::load_scenario_file(
        (out_ / "scenarios" / (std::string(s) + ".yaml")).string());
    EXPECT_DOUBLE_EQ(sc.noise_sigma.lo, 2.0) << s;
    EXPECT_DOUBLE_EQ(sc.noise_sigma.hi, 4.0) << s;
  }
  // A scenario the study does not run is left as shipped.
  const auto down = tweezers::sim::load_scenario_file((out_ / "scenarios/downward.yaml").string());
  EXPECT_NE(down.noise_sigma.hi, 4.0);
}

TEST_F(ConfigTree, CameraAndToolWithoutSideChangeBoth) {
  write({ov("camera.cx", "660"), ov("tool.friction.mu_ts", "0.9")});
  EXPECT_EQ(YAML::LoadFile((out_ / "camera/camera.yaml").string())["cx"].as<double>(), 660.0);
  EXPECT_EQ(YAML::LoadFile((out_ / "camera/world_camera.yaml").string())["cx"].as<double>(), 660.0);
  EXPECT_EQ(
      YAML::LoadFile((out_ / "robot/tweezers.yaml").string())["friction"]["mu_ts"].as<double>(),
      0.9);
}

TEST_F(ConfigTree, BadOverridesNameTheStudyLineTheFileAndTheKey) {
  EXPECT_EQ(error_of({ov("servo.plane.aa", "0")}),
            "s.yaml:7: key 'servo.plane.aa': services/servo.yaml has no key 'plane.aa'");
  EXPECT_EQ(error_of({ov("servo.plane", "0")}),
            "s.yaml:7: key 'servo.plane': services/servo.yaml's 'plane' is a map, the override a "
            "scalar");
  EXPECT_EQ(error_of({ov("scenario.camera.noise_sigma", "3")}),
            "s.yaml:7: key 'scenario.camera.noise_sigma': scenarios/plane_slide.yaml's "
            "'camera.noise_sigma' is a list, the override a scalar");
  EXPECT_NE(error_of({ov("hand.joint", "0")}).find("the target must be one of"), std::string::npos);
}
