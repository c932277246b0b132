// The servo against the simulator's world in one process (tests/servo/sim_loop.hpp):
// the strategies on the sim's physics (actuators, passive joint, capture rule) without
// the tracker or DDS, so each trial takes a few tens of milliseconds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "tests/servo/sim_loop.hpp"

namespace tweezers::servo::testing {
namespace {

std::string source_dir() {
  const char* dir = std::getenv("TWEEZERS_SOURCE_DIR");
  return dir != nullptr ? dir : TWEEZERS_SOURCE_DIR_FALLBACK;
}

SimLoop loop_for(const std::string& scenario) {
  const std::string src = source_dir();
  return SimLoop({src + "/config/services/servo.yaml", src + "/config/services/sim.yaml",
                  src + "/config/scenarios/" + scenario + ".yaml"});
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

// The planned intercept: the tips wait, then go down with the grain instead of rising to
// meet it (Eq. 8's chase, which met it head-on at > 2 m/s relative). This checks the
// plan's direction and that the hand follows it, not a grasp: at 20 cm from rest the
// grain passes the tips at ~2 m/s, beyond what the hand reaches (notes/issue-8-downward.md).
TEST(SimLoop, DownwardTipsAreGoingDownWhenTheGrainReachesThem) {
  SimLoop loop = loop_for("downward");
  for (int seed = 1; seed <= 10; ++seed) {
    const SimTrial r = loop.run(static_cast<std::uint64_t>(seed), 0.3);
    EXPECT_EQ(r.strategy, Strategy::kDownward) << "seed " << seed;
    ASSERT_FALSE(std::isnan(r.tip_vz_at_level)) << "seed " << seed;
    EXPECT_LT(r.tip_vz_at_level, -0.3) << "seed " << seed;
    EXPECT_LT(r.grain_vz_at_level, r.tip_vz_at_level) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tweezers::servo::testing
