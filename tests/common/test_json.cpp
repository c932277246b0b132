#include <gtest/gtest.h>

#include <cmath>

#include "common/json.hpp"
#include "common/stats.hpp"

TEST(Json, WritesNestedStructureWithEscapes) {
  tweezers::common::JsonWriter j;
  j.begin_object().key("a").value(1).key("s").value("x\"y\n").key("v").begin_array();
  j.value(1.5).value(std::nan("")).end_array().key("b").value(true).end_object();
  EXPECT_EQ(j.str(), R"({"a":1,"s":"x\"y\n","v":[1.5,null],"b":true})");
}

TEST(Stats, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const auto s = tweezers::common::summarize(v);
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.p50, 50.0);
  EXPECT_DOUBLE_EQ(s.p99, 99.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
}
