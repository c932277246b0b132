// The timer floor's loop: it wakes, counts its lateness, and stops when told.
#include "services/trials/timer_floor.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace tweezers::trials {
namespace {

TEST(TimerFloor, SamplesEachWakeUpUntilStopped) {
  common::Logger log("timer-floor-test", common::LogLevel::kError);
  TimerFloor floor(0, log);
  // A loaded machine may not run the loop at once: it is given ten seconds to wake thrice.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (floor.wake_ups() < 3 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  floor.stop();
  const common::Summary s = floor.lateness_us();
  EXPECT_GE(s.count, 3U) << "the 1 ms loop never woke thrice";
  EXPECT_EQ(s.count, floor.wake_ups());
  EXPECT_GE(s.min, 0.0) << "a wake-up before its time";
  EXPECT_EQ(floor.priority(), 0) << "normal scheduling was asked";
  const std::size_t n = s.count;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(floor.lateness_us().count, n) << "it went on after stop()";
  floor.stop();  // twice is harmless
}

}  // namespace
}  // namespace tweezers::trials
