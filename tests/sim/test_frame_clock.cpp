#include "sim/world/frame_clock.hpp"

#include <gtest/gtest.h>

namespace tweezers::sim {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

TEST(FrameClock, StampsAdvanceByTheSimulatedPeriodWhateverThePipelineTakes) {
  FrameClock c(3 * kMs);
  c.start(100 * kMs);
  // The pipeline answers in 1.4 ms per 2 ms frame: the stamps still step by 2 ms.
  std::uint64_t now = 100 * kMs;
  for (std::uint64_t k = 0; k < 10; ++k) {
    const std::uint64_t s = c.stamp(k * 2 * kMs, now);
    EXPECT_EQ(s, 100 * kMs + k * 2 * kMs);
    EXPECT_EQ(FrameClock::wait_ns(s, now), s > now ? s - now : 0);
    now = std::max(now, s) + 1'400'000;
  }
  EXPECT_EQ(c.rebases(), 0u);
}

TEST(FrameClock, FallingBehindMovesTheGridUpOnce) {
  FrameClock c(3 * kMs);
  c.start(0);
  EXPECT_EQ(c.stamp(2 * kMs, 2 * kMs), 2 * kMs);
  // A 10 ms stall: the frame is stamped now, and later frames keep the period from it.
  EXPECT_EQ(c.stamp(4 * kMs, 14 * kMs), 14 * kMs);
  EXPECT_EQ(c.rebases(), 1u);
  EXPECT_EQ(c.stamp(6 * kMs, 15 * kMs), 16 * kMs);
  EXPECT_EQ(FrameClock::wait_ns(16 * kMs, 15 * kMs), 1 * kMs);
  EXPECT_EQ(c.rebases(), 1u);
}

}  // namespace
}  // namespace tweezers::sim
