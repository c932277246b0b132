// The monitor's liveliness lines: one when writers are lost, one when they are back.
#include <gtest/gtest.h>

#include "services/monitor/liveliness_log.hpp"

namespace tweezers::monitor {
namespace {

TopicInput topic(std::uint64_t lost, std::int32_t alive) {
  TopicInput t;
  t.topic = "vision/features";
  t.counters.liveliness_lost = lost;
  t.counters.alive_writers = alive;
  return t;
}

TEST(LivelinessLog, LostThenRegainedOnceEach) {
  LivelinessLog log;
  EXPECT_TRUE(log.update({topic(0, 1)}).empty());
  EXPECT_TRUE(log.update({topic(0, 1)}).empty());
  auto e = log.update({topic(1, 0)});
  ASSERT_EQ(e.size(), 1U);
  EXPECT_TRUE(e[0].lost);
  EXPECT_EQ(describe(e[0]), "liveliness lost on 'vision/features': 1 writer not alive, 0 alive");
  EXPECT_TRUE(log.update({topic(1, 0)}).empty());
  e = log.update({topic(1, 1)});
  ASSERT_EQ(e.size(), 1U);
  EXPECT_FALSE(e[0].lost);
  EXPECT_EQ(describe(e[0]), "liveliness regained on 'vision/features': 1 writer alive");
  EXPECT_TRUE(log.update({topic(1, 1)}).empty());
}

TEST(LivelinessLog, ALossBeforeTheFirstLookIsNotReported) {
  LivelinessLog log;
  EXPECT_TRUE(log.update({topic(3, 1)}).empty());
}

}  // namespace
}  // namespace tweezers::monitor
