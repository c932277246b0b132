#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <thread>

#include "runtime/housekeeping.hpp"

namespace tr = tweezers::runtime;

namespace {

int policy_of(pthread_t t, int* priority = nullptr) {
  int policy = -1;
  sched_param p{};
  pthread_getschedparam(t, &policy, &p);
  if (priority) *priority = p.sched_priority;
  return policy;
}

}  // namespace

TEST(NormalSchedulingScope, DoesNothingOnANormalThread) {
  // Its own thread: other tests in this binary leave the main thread real-time.
  std::thread t([] {
    sched_param normal{};
    ASSERT_EQ(pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal), 0);
    tr::NormalSchedulingScope scope;
    EXPECT_FALSE(scope.dropped());
    EXPECT_EQ(policy_of(pthread_self()), SCHED_OTHER);
  });
  t.join();
}

// What the participant's threads get: a thread started inside the scope runs normally,
// and the creating thread is real-time again after it.
TEST(NormalSchedulingScope, ThreadsStartedInsideRunNormallyAndTheCallerGetsItsPolicyBack) {
  std::thread t([] {
    sched_param fifo{};
    fifo.sched_priority = 10;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &fifo) != 0) {
      GTEST_SKIP() << "SCHED_FIFO not permitted here";
    }
    int inner_policy = -1;
    {
      tr::NormalSchedulingScope scope;
      EXPECT_TRUE(scope.dropped());
      EXPECT_EQ(policy_of(pthread_self()), SCHED_OTHER);
      std::thread child([&] { inner_policy = policy_of(pthread_self()); });
      child.join();
    }
    EXPECT_EQ(inner_policy, SCHED_OTHER);
    int priority = 0;
    EXPECT_EQ(policy_of(pthread_self(), &priority), SCHED_FIFO);
    EXPECT_EQ(priority, 10);
    std::thread after([&] { inner_policy = policy_of(pthread_self()); });
    after.join();
    EXPECT_EQ(inner_policy, SCHED_FIFO);
  });
  t.join();
}
