// TeardownDeadline: a teardown that hangs past the limit ends the process with the code it
// was leaving with; one that finishes in time changes nothing.
#include "runtime/teardown_deadline.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace rt = tweezers::runtime;
using namespace std::chrono_literals;

namespace {

// A scope like the trial runner's: the deadline, then the "entities" (a destructor that
// sleeps for hang), then the arming guard.
struct SlowEntity {
  std::chrono::milliseconds hang;
  ~SlowEntity() { std::this_thread::sleep_for(hang); }
};

int scope(std::chrono::milliseconds hang, bool fail, int result) {
  tweezers::common::Logger log("teardown-test");
  rt::TeardownDeadline deadline(100ms, log);
  SlowEntity entity{hang};
  rt::ArmTeardown arm(deadline, 7);
  if (fail) throw std::runtime_error("the work failed");
  arm.result(result);
  return result;
}

}  // namespace

TEST(TeardownDeadline, AHungTeardownExitsWithTheScopesResult) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(scope(5s, false, 0), ::testing::ExitedWithCode(0), "did not finish within 100 ms");
  EXPECT_EXIT(scope(5s, false, 3), ::testing::ExitedWithCode(3), "exiting with 3");
}

TEST(TeardownDeadline, AHungTeardownWhileAFailureUnwindsExitsWithTheFailureCode) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        try {
          scope(5s, true, 0);
        } catch (const std::runtime_error&) {
          std::exit(0);  // not reached: the deadline ends the process first
        }
      },
      ::testing::ExitedWithCode(7), "exiting with 7");
}

TEST(TeardownDeadline, ATeardownInTimeChangesNothing) {
  EXPECT_EQ(scope(10ms, false, 4), 4);
  EXPECT_THROW(scope(10ms, true, 0), std::runtime_error);
}
