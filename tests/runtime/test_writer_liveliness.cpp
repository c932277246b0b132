// Writer::assert_liveliness keeps a writer of a manual-liveliness topic (vision/features)
// alive for its readers while it publishes nothing; once it stops asserting, its readers
// report it lost within the lease (500 ms in config/qos/tweezers.xml). The pair of tests
// at the end differ only in the assertion (liveliness_pair.hpp): a writer that falls
// silent after one sample is lost, one that asserts meanwhile is kept, so the second
// could not pass if assert_liveliness() did nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/runtime/liveliness_pair.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

TEST(WriterLiveliness, AssertingWithoutWritingKeepsTheWriterAlive) {
  tweezers::common::Logger log("liveliness-test", tweezers::common::LogLevel::kWarn);
  const int domain = tweezers::test::test_domain();
  rt::Node writer_node({.name = "liveliness_writer", .domain_id = domain}, log);
  rt::Node reader_node({.name = "liveliness_reader", .domain_id = domain}, log);
  auto writer =
      writer_node.make_writer<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures);
  auto reader = reader_node.make_reader<msgs::FeaturesPubSubType>(
      rt::topics::kFeatures, rt::Role::kFeatures, {.track_liveliness = true});
  ASSERT_TRUE(writer.wait_for_matched(1, 10s)) << "the reader did not match";

  // Two leases and more of asserting, every 100 ms, and no sample.
  const auto assert_for = [&](std::chrono::milliseconds d) {
    const auto end = std::chrono::steady_clock::now() + d;
    while (std::chrono::steady_clock::now() < end) {
      EXPECT_TRUE(writer.assert_liveliness());
      std::this_thread::sleep_for(100ms);
    }
  };
  assert_for(1500ms);
  EXPECT_EQ(writer.health().samples.load(), 0U);
  EXPECT_GE(reader.health().liveliness_changes.load(), 1U) << "the writer never became alive";
  EXPECT_EQ(reader.health().liveliness_lost.load(), 0U) << "lost although it asserted";

  // Silent: lost within a lease, given a loaded machine's slack.
  const auto give_up = std::chrono::steady_clock::now() + 10s;
  while (reader.health().liveliness_lost.load() == 0 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(50ms);
  EXPECT_GE(reader.health().liveliness_lost.load(), 1U) << "a silent writer was never lost";
}

// The project's profile (MANUAL_BY_PARTICIPANT); test_liveliness_by_topic.cpp runs the
// pair under MANUAL_BY_TOPIC.
TEST(WriterLiveliness, AWriterThatNeverAssertsIsLost) {
  EXPECT_GE(tweezers::test::liveliness_losses_after_one_sample("", {}, false), 1U)
      << "a silent writer of a manual-liveliness topic stayed alive";
}

TEST(WriterLiveliness, AWriterThatAssertsIsKept) {
  EXPECT_EQ(tweezers::test::liveliness_losses_after_one_sample("", {}, true), 0U)
      << "lost although it asserted every 100 ms of a 500 ms lease";
}
