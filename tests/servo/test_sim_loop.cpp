// The servo against the simulator's world in one process (tests/servo/sim_loop.hpp):
// the strategies on the sim's physics (actuators, passive joint, capture rule) without
// the tracker or DDS, so each trial takes a few tens of milliseconds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "tests/servo/sim_loop.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::servo::testing {
namespace {

using tweezers::test::source_dir;

SimLoop loop_for(const std::string& scenario, void (*edit)(ServoConfig&) = nullptr) {
  const std::string src = source_dir();
  return SimLoop({src + "/config/services/servo.yaml", src + "/config/services/sim.yaml",
                  src + "/config/scenarios/" + scenario + ".yaml"},
                 edit);
}

int grasps(SimLoop& loop, Strategy expected, int trials) {
  int n = 0;
  for (int seed = 1; seed <= trials; ++seed) {
    const SimTrial r = loop.run(static_cast<std::uint64_t>(seed), 0.3);
    EXPECT_EQ(r.strategy, expected) << "seed " << seed;
    if (r.outcome == sim::Outcome::kGrasped) ++n;
  }
  return n;
}

TEST(SimLoop, PlaneSlideGraspsAtLeastNineOfTen) {
  SimLoop loop = loop_for("plane_slide");
  EXPECT_GE(grasps(loop, Strategy::kPlane, 10), 9);
}

TEST(SimLoop, UpwardGraspsAtLeastNineOfTen) {
  SimLoop loop = loop_for("upward");
  EXPECT_GE(grasps(loop, Strategy::kUpward, 10), 9);
}

// The paper's 1.1 m/s at the tips (a 6.2 cm drop from rest, in view from the release):
// detected from the images as downward (slow, but clear of the table), met by the planned
// intercept and closed ahead of the meeting.
TEST(SimLoop, DownwardGraspsAtLeastNineOfTen) {
  SimLoop loop = loop_for("downward");
  EXPECT_GE(grasps(loop, Strategy::kDownward, 10), 9);
}

// Without the table check, the same slow grain in the air is taken for the plane case
// and not caught.
TEST(SimLoop, DownwardFromRestIsMissedWithoutTheAirRow) {
  SimLoop loop = loop_for("downward", [](ServoConfig& c) { c.strategy_table_clearance_m = 0.0; });
  EXPECT_EQ(grasps(loop, Strategy::kPlane, 3), 0);
}

// The planned intercept: the tips rise a little, wait, then go down with the grain, so
// it passes them slower than under Eq. 8's chase (the exponential law, meet_margin_px 0).
// This checks that purpose, not a grasp: at 20 cm from rest the grain passes the tips at
// ~2 m/s, beyond what this hand reaches (docs/design/downward-intercept.md).
TEST(SimLoop, DownwardInterceptMeetsTheGrainSlowerThanTheChase) {
  const ServoConfig shipped = load_servo_config_file(source_dir() + "/config/services/servo.yaml");
  ASSERT_GT(shipped.downward_meet_margin_px, 0.0);  // the shipped config plans
  // At 30 m/s^2, the acceleration that gives this drop its lowest meeting speed; the
  // shipped 22 m/s^2 is tuned for the 6 cm drop, where it catches.
  SimLoop intercept =
      loop_for("downward_20cm", [](ServoConfig& c) { c.downward_tip_accel = 30.0; });
  SimLoop chase =
      loop_for("downward_20cm", [](ServoConfig& c) { c.downward_meet_margin_px = 0.0; });
  double sum_planned = 0.0, sum_chase = 0.0;
  for (int seed = 1; seed <= 10; ++seed) {
    const SimTrial planned = intercept.run(static_cast<std::uint64_t>(seed), 0.3);
    const SimTrial chased = chase.run(static_cast<std::uint64_t>(seed), 0.3);
    EXPECT_EQ(planned.strategy, Strategy::kDownward) << "seed " << seed;
    ASSERT_FALSE(std::isnan(planned.closest_rel_speed)) << "seed " << seed;
    ASSERT_FALSE(std::isnan(chased.closest_rel_speed)) << "seed " << seed;
    EXPECT_LT(planned.closest_rel_speed, chased.closest_rel_speed) << "seed " << seed;
    sum_planned += planned.closest_rel_speed;
    sum_chase += chased.closest_rel_speed;
  }
  // The plan must beat the chase by a clear margin, not by noise.
  EXPECT_LT(sum_planned / 10.0, sum_chase / 10.0 - 0.2);
}

}  // namespace
}  // namespace tweezers::servo::testing
