// The control step allocates nothing after start-up: every allocation of this test binary
// is counted (replacing the global operator new is the only way to see them all).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "loop_fixture.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

[[gnu::noinline]] void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// noinline: inlined into gtest's `new TestClass` (-O2 with the sanitizers), GCC 12 reports
// free() of operator new's memory (-Wmismatched-new-delete), not seeing that the
// replacement above allocates with malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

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
    const long before = g_allocations.load();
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
    EXPECT_EQ(g_allocations.load() - before, 0) << to_string(s);
  }
}

}  // namespace
}  // namespace tweezers::servo
