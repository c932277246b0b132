#include <gtest/gtest.h>

#include "msgs/tweezers.h"
#include "services/topic/msg_json.hpp"
#include "services/topic/topic_stats.hpp"

namespace topic = tweezers::topic;

TEST(PeriodStats, RateAndSpreadOfThePeriods) {
  topic::PeriodStats s;
  // 2 ms, 2 ms, 4 ms.
  for (std::uint64_t t : {0ULL, 2'000'000ULL, 4'000'000ULL, 8'000'000ULL}) s.add(t);
  EXPECT_EQ(s.samples(), 4u);
  EXPECT_NEAR(s.mean_ms(), 8.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.rate_hz(), 375.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.min_ms(), 2.0);
  EXPECT_DOUBLE_EQ(s.max_ms(), 4.0);
  EXPECT_NEAR(s.std_ms(), 1.1547005, 1e-6);
}

TEST(Hops, OnlyStampsBothSetMakeAHop) {
  const auto hops = topic::hops_of(1000, 3000, 0, 0, 0);
  ASSERT_EQ(hops.size(), 1u);
  EXPECT_STREQ(hops[0].name, "camera");
  EXPECT_DOUBLE_EQ(hops[0].us, 2.0);
  const auto all = topic::hops_of(1000, 3000, 6000, 10000, 20000);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_STREQ(all[4].name, "end_to_end");
  EXPECT_DOUBLE_EQ(all[4].us, 19.0);
}

TEST(DelayStats, PercentilesPerHop) {
  topic::DelayStats d;
  for (int i = 1; i <= 100; ++i) d.add({{"servo", static_cast<double>(i)}});
  const auto rows = d.rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].n, 100u);
  EXPECT_DOUBLE_EQ(rows[0].max_us, 100.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_us, 50.5);
  EXPECT_GE(rows[0].p99_us, 98.0);
}

TEST(MsgJson, FrameShowsItsHeaderNotItsPixels) {
  auto f = std::make_unique<tweezers::msgs::Frame>();
  f->trace().frame_seq(12);
  f->width(64);
  f->height(48);
  const std::string j = topic::json_line(*f);
  EXPECT_NE(j.find("\"frame_seq\":12"), std::string::npos) << j;
  EXPECT_NE(j.find("\"width\":64"), std::string::npos) << j;
  EXPECT_LT(j.size(), 600u) << "pixels leaked into the JSON";
}
