#include <gtest/gtest.h>

#include <thread>

#include "runtime/loop.hpp"

using namespace std::chrono_literals;
namespace tr = tweezers::runtime;

TEST(PeriodicLoop, RunsUntilToldToStop) {
  tr::PeriodicLoop loop(1ms);
  int steps = 0;
  loop.run([&] { return steps < 20; }, [&](std::uint64_t) { ++steps; });
  EXPECT_EQ(steps, 20);
  EXPECT_EQ(loop.stats().iterations(), 20u);
  EXPECT_DOUBLE_EQ(loop.stats().period_us(), 1000.0);
}

TEST(PeriodicLoop, CountsOverrunsAndSkipsMissedTicks) {
  tr::PeriodicLoop loop(1ms);
  int steps = 0;
  loop.run([&] { return steps < 5; },
           [&](std::uint64_t) {
             ++steps;
             std::this_thread::sleep_for(5ms);  // five periods per step
           });
  EXPECT_EQ(loop.stats().overruns(), 5u);
}

TEST(LoopStats, PercentilesFromHistogram) {
  tr::LoopStats s;
  for (int i = 0; i < 99; ++i) s.record(10'000, false);  // 10 us
  s.record(500'000, true);                               // 500 us
  EXPECT_EQ(s.iterations(), 100u);
  EXPECT_EQ(s.overruns(), 1u);
  EXPECT_DOUBLE_EQ(s.lateness_percentile_us(0.5), 11.0);
  EXPECT_DOUBLE_EQ(s.max_lateness_us(), 500.0);
}

// The counts system/diagnostics exports as a Prometheus histogram: per bound of
// common/latency_buckets.hpp (a value on a bound counts in it), and the sum.
TEST(LoopStats, CountsLatenessOnTheExportBounds) {
  tr::LoopStats s;
  s.record(5'000, false);        // <= 10 us
  s.record(10'000, false);       // on the bound: still <= 10 us
  s.record(10'001, false);       // <= 20 us
  s.record(3'000'000, true);     // <= 5 ms
  s.record(500'000'000, false);  // above every bound
  EXPECT_EQ(s.lateness_bucket(0), 2u);
  EXPECT_EQ(s.lateness_bucket(1), 1u);
  EXPECT_EQ(s.lateness_bucket(8), 1u);
  EXPECT_EQ(s.lateness_bucket(tweezers::common::kLatencyBounds), 1u);
  EXPECT_NEAR(s.lateness_sum_s(), 0.503025001, 1e-12);
}

TEST(Realtime, NotPermittedIsAWarningNotAFailure) {
  tweezers::common::Logger log("test", tweezers::common::LogLevel::kOff);
  // Whatever this machine permits, the call returns and the thread keeps running.
  tr::apply_realtime({.fifo_priority = 10, .cpu = 0, .lock_memory = false}, log);
  SUCCEED();
}
