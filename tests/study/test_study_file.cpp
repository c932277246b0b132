#include "services/study/study_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "common/config.hpp"

namespace ts = tweezers::study;
using tweezers::common::ConfigError;

namespace {

std::string error_of(const std::string& text) {
  try {
    ts::parse_study(text, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(name: demo
scenarios: [plane_slide, downward]
trials: 12
seed: 4711
baseline: shipped
variants:
  - name: shipped
  - name: eq10_off
    claim: grasping mostly works without Eq. 10
    set:
      servo.plane.a: 0
      scenario.camera.noise_sigma: [2.0, 4.0]
sweeps:
  - axis: focal
    unit: px
    nominal: 2370
    keys: [belief.camera.fx, belief.camera.fy]
    values: [2251.5, 2488.5]
  - axis: friction
    keys: [scenario.fingers.friction_scale]
    values: [[0.6, 0.8], [1.2, 1.4]]
    x: [0.7, 1.3]
)";

}  // namespace

TEST(StudyFile, ParsesVariantsAndExpandsSweeps) {
  const ts::Study s = ts::parse_study(kGood, "s.yaml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.scenarios, (std::vector<std::string>{"plane_slide", "downward"}));
  EXPECT_EQ(s.trials, 12);
  EXPECT_EQ(s.seed, 4711u);
  EXPECT_EQ(s.baseline, "shipped");
  ASSERT_EQ(s.variants.size(), 6u);
  EXPECT_EQ(s.variants[1].name, "eq10_off");
  ASSERT_EQ(s.variants[1].set.size(), 2u);
  EXPECT_EQ(s.variants[1].set[0].key, "servo.plane.a");
  EXPECT_EQ(s.variants[1].set[0].value.as<std::string>(), "0");
  EXPECT_TRUE(s.variants[1].set[1].value.IsSequence());
  EXPECT_EQ(s.variants[1].set[0].where, "s.yaml:11");
  EXPECT_EQ(s.variants[2].name, "focal=2251.5");
  EXPECT_EQ(s.variants[2].axis, "focal");
  EXPECT_DOUBLE_EQ(s.variants[2].x, 2251.5);
  ASSERT_EQ(s.variants[2].set.size(), 2u);
  EXPECT_EQ(s.variants[2].set[1].key, "belief.camera.fy");
  EXPECT_EQ(s.variants[5].name, "friction=1.3");
  EXPECT_TRUE(s.variants[5].set[0].value.IsSequence());
  ASSERT_EQ(s.sweeps.size(), 2u);
  EXPECT_TRUE(s.sweeps[0].has_nominal);
  EXPECT_FALSE(s.sweeps[1].has_nominal);
}

TEST(StudyFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("name: x\nscenarios: [plane_slide]\nvariants:\n  - name: a\n    sett: {}\n"),
            "s.yaml:5: key 'variants[0].sett': unknown key");
  EXPECT_EQ(error_of("name: x\nscenarios: [sideways]\nvariants: [{name: a}]\n"),
            "s.yaml:2: key 'scenarios': 'sideways' is not one of plane_slide, upward, downward");
  EXPECT_EQ(error_of("name: x\nscenarios: [upward]\nvariants:\n  - name: a\n  - name: a\n"),
            "s.yaml:5: key 'name': variant 'a' is defined twice");
  EXPECT_EQ(error_of("name: x\nscenarios: [upward]\nvariants:\n  - name: a\n    set:\n      "
                     "plane: 0\n"),
            "s.yaml:6: key 'variants[0].set.plane': must read 'target.key' (e.g. servo.plane.a)");
  EXPECT_EQ(error_of("name: x\nscenarios: [upward]\ntrials: 0\nvariants: [{name: a}]\n"),
            "s.yaml:3: key 'trials': must be an integer 1..100000");
  EXPECT_EQ(error_of("name: x\nscenarios: [upward]\nbaseline: b\nvariants: [{name: a}]\n"),
            "s.yaml:3: key 'baseline': 'b' is not a variant");
  EXPECT_EQ(error_of("name: x\nscenarios: [upward]\nvariants: [{name: a}]\nsweeps:\n  - axis: f\n"
                     "    keys: [camera.fx]\n    values: [[1, 2]]\n"),
            "s.yaml:7: key 'sweeps[0].values[0]': is not a number: give the plotted values in 'x'");
  EXPECT_EQ(error_of("name: x\nvariants: [{name: a}]\n"), "s.yaml:1: key 'scenarios': is required");
  EXPECT_NE(error_of("name: [unclosed\n").find("s.yaml:"), std::string::npos);
}

TEST(StudyFile, TheShippedStudiesParse) {
  const char* src = std::getenv("TWEEZERS_SOURCE_DIR");
  if (!src) GTEST_SKIP() << "needs TWEEZERS_SOURCE_DIR (set by ctest)";
  for (const char* f : {"ablations.yaml", "robustness.yaml"}) {
    const ts::Study s = ts::load_study_file(std::string(src) + "/config/studies/" + f);
    EXPECT_GE(s.variants.size(), 2u) << f;
  }
}
