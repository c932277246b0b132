#include <gtest/gtest.h>

#include <string>

#include "common/config.hpp"
#include "services/servo/config.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::servo {
namespace {

using tweezers::test::source_dir;

TEST(ServoConfig, LoadsTheShippedFile) {
  const ServoConfig c = load_servo_config_file(source_dir() + "/config/services/servo.yaml");
  EXPECT_DOUBLE_EQ(c.frame_period_s, 1.0 / 500.0);
  EXPECT_GT(c.gain, 0.0);
  EXPECT_FALSE(c.task_joints.empty());
  EXPECT_EQ(c.strategy.fixed, Strategy::kNone);
  EXPECT_EQ(c.freshness.max_feature_age_ns, 6'000'000u);
}

std::string shipped_with(const std::string& from, const std::string& to) {
  std::string text;
  {
    std::FILE* f = std::fopen((source_dir() + "/config/services/servo.yaml").c_str(), "r");
    if (f == nullptr) return text;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
  }
  const auto pos = text.find(from);
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

void expect_refused(const std::string& text, const std::string& needle) {
  try {
    load_servo_config(common::ConfigMap::load_string(text, "servo-test.yaml"));
    FAIL() << "accepted, expected an error about " << needle;
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("servo-test.yaml:"), std::string::npos) << e.what();
  }
}

TEST(ServoConfig, RefusesBadValuesNamingTheKey) {
  expect_refused(shipped_with("gain: 45.0", "gain: -1.0"), "law.gain");
  expect_refused(shipped_with("mode: auto", "mode: sideways"), "strategy.mode");
  expect_refused(shipped_with("k_max: 60.0", "k_max: 5.0"), "k_min");
  expect_refused(shipped_with("closing_time_s: 0.03", "closing_time_s: 0.5"), "closing_time_s");
  expect_refused(shipped_with("law:", "lawz:"), "law");
  expect_refused(shipped_with("feedforward: true", "feedforward: true\n  gian: 3"), "gian");
}

TEST(ServoConfig, FreshnessOfMoreThanAFewFramePeriodsIsRefusedNamingBothKeys) {
  // 500 Hz: five periods are 10 ms.
  expect_refused(shipped_with("max_feature_age_ms: 6.0", "max_feature_age_ms: 10.5"),
                 "freshness.max_feature_age_ms");
  expect_refused(shipped_with("max_feature_age_ms: 6.0", "max_feature_age_ms: 10.5"),
                 "frame_rate_hz");
  expect_refused(shipped_with("max_joint_age_ms: 5.0", "max_joint_age_ms: 50.0"),
                 "freshness.max_joint_age_ms");
  expect_refused(shipped_with("frame_rate_hz: 500", "frame_rate_hz: 1000"),
                 "freshness.max_feature_age_ms");
  EXPECT_NO_THROW(load_servo_config(common::ConfigMap::load_string(
      shipped_with("max_feature_age_ms: 6.0", "max_feature_age_ms: 10.0"), "servo-test.yaml")));
}

}  // namespace
}  // namespace tweezers::servo
