// The control step allocates nothing after start-up: every allocation of this test binary
// is counted (tests/support/alloc_counter.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "loop_fixture.hpp"
#include "tests/support/alloc_counter.hpp"

namespace tweezers::servo {
namespace {

TEST(NoAllocation, ManyStepsOfEveryStrategyAllocateNothing) {
  for (Strategy s : {Strategy::kPlane, Strategy::kUpward, Strategy::kDownward, Strategy::kNone}) {
    testing::World w = testing::World::load();
    w.config.strategy.fixed = s;
    testing::Loop loop(w);
    loop.set_grain_gap(0.010);
    const Eigen::Vector2d start = loop.tip_uv();
    loop.step(true, start.x() + 30.0, start.y() + 20.0, 0.0, -2000.0);  // warm-up
    const tweezers::test::AllocationCounter counter;
    double v = start.y() + 20.0, dv = -2000.0;
    for (int i = 0; i < 2000; ++i) {
      loop.step(i % 97 != 0, start.x() + 30.0, v, -100.0, dv);
      if (i == 500) loop.set_image_scale(0.5);
      if (i % 300 == 0) loop.controller().reset(static_cast<std::uint64_t>(i));
      v += dv * loop.dt();
      dv = std::min(dv + 40.0, 500.0);
    }
    CommandOut c;
    StatusOut st;
    loop.controller().missed_deadline(c, st);
    EXPECT_EQ(counter.count(), 0) << to_string(s);
  }
}

}  // namespace
}  // namespace tweezers::servo
