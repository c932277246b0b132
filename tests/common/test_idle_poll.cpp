#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <thread>

#include "common/idle_poll.hpp"

namespace common = tweezers::common;

TEST(IdlePoller, OneSchedIdleSpinnerPerAllowedCpuUntilItGoes) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
  const auto cpus = static_cast<std::size_t>(CPU_COUNT(&allowed));
  common::Logger log("idle-poll-test");
  log.set_level(common::LogLevel::kError);
  std::vector<pid_t> ids;
  {
    common::IdlePoller poller(log);
    EXPECT_EQ(poller.size(), cpus);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (poller.thread_ids().size() < cpus && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ids = poller.thread_ids();
    ASSERT_EQ(ids.size(), cpus);
    for (const pid_t id : ids) EXPECT_EQ(sched_getscheduler(id), SCHED_IDLE) << "thread " << id;
  }
  // Gone with the poller: its threads have exited (the kernel lets a joined thread's id go
  // a moment after the join returns).
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (const pid_t id : ids) {
    while (sched_getscheduler(id) != -1 && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(sched_getscheduler(id), -1) << "thread " << id;
  }
}
