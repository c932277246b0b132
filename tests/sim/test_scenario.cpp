#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "sim/world/scenario.hpp"

namespace tweezers::sim {
namespace {

std::string source_dir() {
  const char* dir = std::getenv("TWEEZERS_SOURCE_DIR");
  return dir ? dir : ".";
}

const char* kGood = R"(case: upward
duration_s: 0.8
window_s: 0.2
hold_s: 0.1
target:
  radius: 0.005
  density: 1050
  start_x: [0.01, 0.04]
  start_y: [-0.003, 0.003]
  start_z: [-0.2, -0.2]
  velocity_x: [-0.08, 0.0]
  velocity_y: [-0.01, 0.01]
  velocity_z: [2.05, 2.15]
  table_friction: [0.0, 0.0]
  restitution: 0.3
fingers:
  shore_a: 50
  friction_scale: [0.9, 1.1]
camera:
  fps: 500
  exposure_us: 250
  noise_sigma: [1.0, 2.0]
  motion_blur: true
)";

std::string error_of(const std::string& text) {
  try {
    load_scenario(common::ConfigMap::load_string(text, "bad.yaml"), "bad");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(Scenario, GoodTextLoads) {
  const Scenario s = load_scenario(common::ConfigMap::load_string(kGood, "good.yaml"), "good");
  EXPECT_EQ(s.kind, Case::kUpward);
  EXPECT_DOUBLE_EQ(s.start_z.lo, -0.2);
  EXPECT_DOUBLE_EQ(s.vel_z.hi, 2.15);
  EXPECT_DOUBLE_EQ(s.shore_a, 50.0);
}

TEST(Scenario, UnknownKeyIsRefusedWithFileLineAndKey) {
  const std::string e =
      error_of(replace(kGood, "  density: 1050\n", "  density: 1050\n  colour: red\n"));
  EXPECT_NE(e.find("bad.yaml:8"), std::string::npos) << e;
  EXPECT_NE(e.find("target.colour"), std::string::npos) << e;
}

TEST(Scenario, BadValuesAreRefusedWithFileLineAndKey) {
  struct Case {
    std::string from, to, line, key;
  };
  const Case cases[] = {
      {"radius: 0.005", "radius: -1", "bad.yaml:6", "target.radius"},
      {"radius: 0.005", "radius: big", "bad.yaml:6", "target.radius"},
      {"case: upward", "case: sideways", "bad.yaml:1", "case"},
      {"start_x: [0.01, 0.04]", "start_x: [0.04, 0.01]", "bad.yaml:8", "target.start_x"},
      {"start_x: [0.01, 0.04]", "start_x: [0.01]", "bad.yaml:8", "target.start_x"},
      {"exposure_us: 250", "exposure_us: 5000", "bad.yaml:21", "camera.exposure_us"},
      {"motion_blur: true", "motion_blur: maybe", "bad.yaml:23", "camera.motion_blur"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(replace(kGood, c.from, c.to));
    EXPECT_NE(e.find(c.line), std::string::npos) << c.to << " -> " << e;
    EXPECT_NE(e.find(c.key), std::string::npos) << c.to << " -> " << e;
  }
}

TEST(Scenario, MissingKeyIsRefused) {
  const std::string e = error_of(replace(kGood, "  restitution: 0.3\n", ""));
  EXPECT_NE(e.find("restitution"), std::string::npos) << e;
}

TEST(Scenario, PlaneCaseRefusesAHeight) {
  std::string text = replace(kGood, "case: upward", "case: plane");
  text = replace(text, "velocity_z: [2.05, 2.15]", "velocity_z: [0.0, 0.0]");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("target.start_z"), std::string::npos) << e;
}

TEST(Scenario, NamesThatAreNotPlainWordsAreRefused) {
  EXPECT_THROW(load_named_scenario(source_dir() + "/config/scenarios", "../etc/passwd"),
               common::ConfigError);
  EXPECT_THROW(load_named_scenario(source_dir() + "/config/scenarios", "no_such"),
               common::ConfigError);
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"plane_slide", "upward", "downward"}) {
    const Scenario s = load_named_scenario(source_dir() + "/config/scenarios", name);
    EXPECT_EQ(s.name, name);
  }
}

TEST(Scenario, SamplingIsDeterministicAndWithinRanges) {
  const Scenario s = load_scenario(common::ConfigMap::load_string(kGood, "good.yaml"), "good");
  const TrialDraw a = sample_trial(s, 99), b = sample_trial(s, 99), c = sample_trial(s, 100);
  EXPECT_EQ(a.start_x, b.start_x);
  EXPECT_EQ(a.noise_seed, b.noise_seed);
  EXPECT_NE(a.start_x, c.start_x);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const TrialDraw d = sample_trial(s, seed);
    EXPECT_GE(d.vel_z, 2.05);
    EXPECT_LE(d.vel_z, 2.15);
    EXPECT_DOUBLE_EQ(d.start_z, -0.2);
  }
}

}  // namespace
}  // namespace tweezers::sim
