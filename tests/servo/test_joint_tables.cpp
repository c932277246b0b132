#include "services/servo/joint_tables.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/config.hpp"
#include "tests/servo/loop_fixture.hpp"

namespace tweezers::servo {
namespace {

using testing::World;

TEST(JointTables, WeighTheTaskJointsBySpeedAndHoldThePosture) {
  const World w = World::load();
  const JointTables t = joint_tables(w.config, w.robot);
  const int n = w.robot.num_actuated();
  ASSERT_EQ(t.speed.size(), n);
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(t.speed(i), 0.0);
    EXPECT_DOUBLE_EQ(t.accel(i), t.speed(i) / w.config.accel_time_s);
    EXPECT_LE(t.limits.lower(i), t.limits.upper(i));
    EXPECT_TRUE(t.weights(i) == 0.0 || t.weights(i) == t.speed(i));
  }
  for (const std::string& name : w.config.task_joints) {
    const auto index = w.robot.find_actuated(name);
    ASSERT_TRUE(index.has_value()) << name;
    EXPECT_EQ(t.weights(*index), t.speed(*index)) << name;
  }
}

void expect_refused(void (*edit)(ServoConfig&), const std::string& needle) {
  const World w = World::load(edit);
  try {
    (void)joint_tables(w.config, w.robot);
    FAIL() << "accepted, expected an error about " << needle;
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(JointTables, RefuseJointsAndPosturesTheModelDoesNotHaveNamingThem) {
  expect_refused([](ServoConfig& c) { c.task_joints.push_back("elbow_nowhere"); },
                 "'elbow_nowhere' is not an actuated joint");
  expect_refused(
      [](ServoConfig& c) {
        c.posture.push_back({"elbow_nowhere", 0.0});
      },
      "'elbow_nowhere' is not one of task_joints");
  expect_refused([](ServoConfig& c) { c.posture.at(0).value = 1e6; }, "is outside its limits");
}

}  // namespace
}  // namespace tweezers::servo
