// Writer::assert_liveliness under MANUAL_BY_TOPIC: the project's QoS profiles with
// vision/features' liveliness kind changed to it, in a process of its own (Fast DDS
// loads profiles once per process). A writer that never asserts is lost at the reader;
// one that asserts every 100 ms is kept. Both endpoints are reliable here: with Fast DDS
// 2.9 a best-effort MANUAL_BY_TOPIC writer is never reported alive at the reader, neither
// by a write nor by an assertion (docs/known-limits.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/runtime/liveliness_pair.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_env.hpp"

namespace {

// config/qos/tweezers.xml with every MANUAL_BY_PARTICIPANT (vision/features' profiles
// only) made MANUAL_BY_TOPIC, written into dir.
std::string by_topic_profiles(const tweezers::test::TempDir& dir) {
  std::ifstream in(tweezers::test::source_path("config/qos/tweezers.xml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string from = "MANUAL_BY_PARTICIPANT", to = "MANUAL_BY_TOPIC";
  int replaced = 0;
  for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
    xml.replace(at, from.size(), to);
    ++replaced;
  }
  EXPECT_GE(replaced, 2) << "vision/features' profiles no longer use MANUAL_BY_PARTICIPANT";
  const std::string path = dir.str() + "/by_topic.xml";
  std::ofstream(path) << xml;
  return path;
}

const tweezers::runtime::EntityOverrides kReliable{.reliable = true};

}  // namespace

TEST(WriterLivelinessByTopic, AWriterThatNeverAssertsIsLostOneThatAssertsIsKept) {
  // ctest names the project's profiles as Fast DDS's default, which it would load first.
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  tweezers::test::TempDir dir("liveliness_by_topic");
  const std::string qos = by_topic_profiles(dir);
  EXPECT_GE(tweezers::test::liveliness_losses_after_one_sample(qos, kReliable, false), 1U)
      << "a silent MANUAL_BY_TOPIC writer stayed alive";
  EXPECT_EQ(tweezers::test::liveliness_losses_after_one_sample(qos, kReliable, true), 0U)
      << "lost although it asserted every 100 ms of a 500 ms lease";
}
