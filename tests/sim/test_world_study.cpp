// The world-side keys the studies need: rigid fingers and command delay.
#include <gtest/gtest.h>

#include "world_fixture.hpp"

namespace tweezers::sim {
namespace {

using testing::fixed;
using testing::WorldFixture;

Scenario still_grain() {
  Scenario s = testing::upward_scenario();
  s.start_x = fixed(0.3);
  return s;
}

TEST(WorldStudyKeys, ARigidFingerNeverTurns) {
  for (const bool rigid : {false, true}) {
    WorldFixture f;
    WorldParams p = f.params;
    p.rigid_fingers = rigid;
    World w{f.robot, f.camera, testing::grip_model(), p};
    w.reset(still_grain(), 1);
    // A light grip: gravity alone turns a soft finger's tweezers.
    w.set_command(f.hold(0.3, false));
    w.run_until(0.1);
    if (rigid) {
      EXPECT_EQ(w.passive().grip_angle, 0.0);
    } else {
      EXPECT_GT(w.passive().grip_angle, 0.1);
    }
  }
}

TEST(WorldStudyKeys, DelayedCommandsApplyThatManyCommandsLater) {
  for (const int delay : {0, 2}) {
    WorldFixture f;
    WorldParams p = f.params;
    p.command_delay_frames = delay;
    World w{f.robot, f.camera, testing::grip_model(), p};
    w.reset(still_grain(), 1);
    HandCommand move = f.hold(2.9, false);
    move.mode = CommandMode::kVelocity;
    move.qdot_d.setConstant(0.5);
    const Eigen::VectorXd q0 = w.q();
    w.set_command(move);
    for (int k = 0; k < 20; ++k) w.step();
    EXPECT_EQ((w.q() - q0).norm() > 1e-6, delay == 0) << "delay " << delay;
    for (int i = 0; i < delay; ++i) {
      EXPECT_LT((w.q() - q0).norm(), 1e-6) << "delay " << delay << ", command " << i;
      w.set_command(f.hold(2.9, false));
      for (int k = 0; k < 20; ++k) w.step();
    }
    EXPECT_GT((w.q() - q0).norm(), 1e-6) << "delay " << delay;
  }
}

}  // namespace
}  // namespace tweezers::sim
