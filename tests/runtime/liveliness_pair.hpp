#pragma once
// A writer of vision/features (manual liveliness, 500 ms lease) that writes one sample,
// so it is alive at the reader, and then writes nothing for three leases, asserting its
// liveliness every 100 ms or not at all. Run both ways, the only difference is
// Writer::assert_liveliness(): without it the reader must lose the writer, with it never.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::test {

// How often the reader lost the writer. qos_file "" is the project's profiles; overrides
// apply to both endpoints.
inline std::uint64_t liveliness_losses_after_one_sample(const std::string& qos_file,
                                                        const runtime::EntityOverrides& overrides,
                                                        bool assert_meanwhile) {
  using namespace std::chrono_literals;
  namespace rt = tweezers::runtime;
  namespace msgs = tweezers::msgs;
  common::Logger log("liveliness-test", common::LogLevel::kWarn);
  const int domain = test_domain();
  rt::Node writer_node({.name = "liveliness_writer", .domain_id = domain, .qos_file = qos_file},
                       log);
  rt::Node reader_node({.name = "liveliness_reader", .domain_id = domain, .qos_file = qos_file},
                       log);
  auto writer = writer_node.make_writer<msgs::FeaturesPubSubType>(rt::topics::kFeatures,
                                                                  rt::Role::kFeatures, overrides);
  // The reader asks to track liveliness, as the monitor's do (no reader tracks it unless
  // it asks, NodeOptions::sample_timers).
  runtime::EntityOverrides reader_overrides = overrides;
  if (!reader_overrides.track_liveliness) reader_overrides.track_liveliness = true;
  auto reader = reader_node.make_reader<msgs::FeaturesPubSubType>(
      rt::topics::kFeatures, rt::Role::kFeatures, reader_overrides);
  EXPECT_TRUE(writer.wait_for_matched(1, 10s)) << "the reader did not match";
  EXPECT_TRUE(writer.write(msgs::Features{}));
  const auto alive_by = std::chrono::steady_clock::now() + 10s;
  while (reader.health().alive_writers.load() == 0 && std::chrono::steady_clock::now() < alive_by)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(reader.health().alive_writers.load(), 1) << "the writer never became alive";
  // Three leases: a silent writer is lost within one, with a loaded machine's slack.
  const auto end = std::chrono::steady_clock::now() + 1500ms;
  while (std::chrono::steady_clock::now() < end) {
    if (assert_meanwhile) {
      EXPECT_TRUE(writer.assert_liveliness());
    }
    std::this_thread::sleep_for(100ms);
  }
  return reader.health().liveliness_lost.load();
}

}  // namespace tweezers::test
