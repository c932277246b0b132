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

TEST(Json, DoublesGoThroughAndBackUnchanged) {
  // Values a %.10g format would cut: more than ten significant digits, tiny, huge, negative.
  const double values[] = {0.1,     1.0 / 3.0, 123456.78901234567, 1e-300, 6.02214076e23,
                           -2.5e-7, 1e308,     4.9e-324,           0.0,    -1.7976931348623157e308};
  for (const double d : values) {
    tweezers::common::JsonWriter j;
    j.begin_array().value(d).end_array();
    const double back = std::strtod(j.str().c_str() + 1, nullptr);
    EXPECT_EQ(back, d) << j.str();
    EXPECT_EQ(std::signbit(back), std::signbit(d)) << j.str();
  }
}

TEST(Json, InvalidUtf8IsReplacedSoTheOutputStaysValid) {
  tweezers::common::JsonWriter j;
  // A lone continuation byte, a truncated sequence, an overlong encoding; then valid text.
  j.begin_object().key("bad\xff").value(std::string("a\x80z \xe2\x82 \xc0\xaf é")).end_object();
  const std::string& s = j.str();
  EXPECT_EQ(s.find('\xff'), std::string::npos) << s;
  EXPECT_EQ(s.find('\x80'), std::string::npos) << s;
  EXPECT_NE(s.find("\xef\xbf\xbd"), std::string::npos) << s;  // U+FFFD
  EXPECT_NE(s.find("é"), std::string::npos) << s;
  EXPECT_EQ(s.rfind("{\"bad\xef\xbf\xbd\":\"a\xef\xbf\xbdz ", 0), 0u) << s;
}

TEST(Json, KeepsKeyOrderAndNestsRawJson) {
  tweezers::common::JsonWriter inner;
  inner.begin_object().key("z").value(1).key("a").value(2).end_object();
  tweezers::common::JsonWriter j;
  j.begin_object().key("b").raw(inner.str()).key("a").array(std::vector<int>{1, 2}).end_object();
  EXPECT_EQ(j.str(), R"({"b":{"z":1,"a":2},"a":[1,2]})");
  EXPECT_THROW(j.raw("{not json"), std::invalid_argument);
}
