// --sample-timers off: no DDS deadline on writers or readers and no liveliness tracking
// unless asked, so Fast DDS restarts no timer per sample; a reader still counts deadline
// misses, from the gaps between its samples' reception times.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <thread>

#include "common/cli.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "tests/support/test_env.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

bool infinite(const eprosima::fastrtps::Duration_t& d) {
  return d == eprosima::fastrtps::c_TimeInfinite;
}

}  // namespace

TEST(SampleTimers, OffSetsNoDdsTimerAndCountsMissesFromReceptionGaps) {
  tweezers::common::Logger log("test");
  const int domain = tweezers::test::test_domain() + 5;
  const tr::DeadlinePolicy rate{.camera_rate_hz = 500.0};
  tr::Node writer_node(
      {.name = "timers-w", .domain_id = domain, .deadlines = rate, .sample_timers = false}, log);
  tr::Node reader_node(
      {.name = "timers-r", .domain_id = domain, .deadlines = rate, .sample_timers = false}, log);
  auto out = writer_node.make_writer<msgs::JointStatePubSubType>(tr::topics::kJointState,
                                                                 tr::Role::kState);
  auto in = reader_node.make_reader<msgs::JointStatePubSubType>(tr::topics::kJointState,
                                                                tr::Role::kState);
  auto watched = reader_node.make_reader<msgs::JointStatePubSubType>(
      tr::topics::kJointState, tr::Role::kState, {.track_liveliness = true});
  EXPECT_TRUE(infinite(out.native()->get_qos().deadline().period));
  EXPECT_TRUE(infinite(in.native()->get_qos().deadline().period));
  EXPECT_TRUE(infinite(in.native()->get_qos().liveliness().lease_duration));
  EXPECT_FALSE(infinite(watched.native()->get_qos().liveliness().lease_duration))
      << "a reader that asks keeps the profile's lease";
  // Both sides matched (the reader's side can come after the writer's).
  ASSERT_TRUE(out.wait_for_matched(2, 10s));
  ASSERT_TRUE(in.wait_for_matched(1, 10s));
  msgs::JointState js;
  const auto write_for = [&](int n) {
    for (int i = 0; i < n; ++i) {
      out.write(js);
      std::this_thread::sleep_for(500us);
      while (in.take(js)) {
      }
    }
  };
  write_for(50);
  const auto before = in.health().deadline_missed.load();
  const auto written_before = out.health().deadline_missed.load();
  const auto samples_before = in.health().samples.load();
  ASSERT_GT(samples_before, 0u) << "nothing reached the reader before the gap";
  std::this_thread::sleep_for(25ms);  // 8 deadlines of 3 ms
  // While the writer is silent the misses are not counted yet, but the diagnostics show
  // them, as a DDS timer would have counted them by now.
  const auto silent = in.health().deadline_missed_at(tr::gap_clock_ns()) - before;
  EXPECT_GE(silent, 8u) << "a silence of 25 ms shows as 8 misses of 3 ms while it lasts";
  write_for(5);
  EXPECT_GE(out.health().deadline_missed.load() - written_before, 8u)
      << "the writer counts the gap between its writes";
  const auto missed = in.health().deadline_missed.load() - before;
  ASSERT_GT(in.health().samples.load(), samples_before) << "nothing reached it after the gap";
  EXPECT_GE(missed, 8u) << "a 25 ms gap is at least 8 misses of 3 ms";
  EXPECT_LT(missed, 40u);
}

TEST(SampleTimers, GapCountsAndTheOngoingSilenceNeverGoBack) {
  tr::TopicHealth h;
  h.count_gap(1'000'000);  // no deadline: nothing counted
  EXPECT_EQ(h.deadline_missed_at(100'000'000), 0u);
  h.gap_deadline_ns = 3'000'000;
  h.count_gap(10'000'000);
  EXPECT_EQ(h.deadline_missed_at(12'000'000), 0u) << "within the deadline";
  EXPECT_EQ(h.deadline_missed_at(20'000'000), 3u) << "10 ms of silence so far: 3 misses";
  EXPECT_EQ(h.deadline_missed.load(), 0u) << "not counted until the gap ends";
  h.count_gap(21'000'000);  // the gap ends: 11 ms, 3 misses
  EXPECT_EQ(h.deadline_missed.load(), 3u);
  EXPECT_EQ(h.deadline_missed_at(22'000'000), 3u);
  // A gap that ended between the two loads of a snapshot would read as fewer: the
  // snapshot keeps the highest it gave.
  h.last_sample_ns.store(21'000'000);
  EXPECT_EQ(h.deadline_missed_at(40'000'000), 9u);
  h.deadline_missed.store(3);
  h.last_sample_ns.store(40'000'000);
  EXPECT_EQ(h.deadline_missed_at(40'000'001), 9u);
}

TEST(SampleTimers, DdsKeepsTheDeadlineOnBothSides) {
  tweezers::common::Logger log("test");
  tr::Node node({.name = "timers-dds",
                 .domain_id = tweezers::test::test_domain() + 6,
                 .deadlines = {.camera_rate_hz = 500.0},
                 .sample_timers = true},
                log);
  auto out =
      node.make_writer<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  auto in = node.make_reader<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  EXPECT_FALSE(infinite(out.native()->get_qos().deadline().period));
  EXPECT_FALSE(infinite(in.native()->get_qos().deadline().period));
  EXPECT_FALSE(infinite(in.native()->get_qos().liveliness().lease_duration));
}

TEST(SampleTimers, OptionAndEnvironment) {
  auto parse = [](std::vector<const char*> argv) {
    tweezers::common::Cli cli("t", "t");
    tr::add_node_options(cli, "t", "");
    cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
    return tr::node_options(cli);
  };
  EXPECT_FALSE(parse({"t"}).sample_timers) << "off is the default";
  EXPECT_FALSE(parse({"t", "--sample-timers", "off"}).sample_timers);
  EXPECT_TRUE(parse({"t", "--sample-timers", "dds"}).sample_timers);
  EXPECT_THROW(parse({"t", "--sample-timers", "no"}), tweezers::common::CliError);
  EXPECT_TRUE(parse({"t"}).frame_data_sharing);
  EXPECT_FALSE(parse({"t", "--frame-data-sharing", "off"}).frame_data_sharing);
  EXPECT_THROW(parse({"t", "--frame-data-sharing", "no"}), tweezers::common::CliError);
  EXPECT_TRUE(parse({"t"}).same_host_udp);
  EXPECT_FALSE(parse({"t", "--same-host-udp", "no"}).same_host_udp);
  EXPECT_THROW(parse({"t", "--same-host-udp", "off"}), tweezers::common::CliError);
  setenv("TWEEZERS_SAMPLE_TIMERS", "dds", 1);
  EXPECT_TRUE(parse({"t"}).sample_timers);
  EXPECT_FALSE(parse({"t", "--sample-timers", "off"}).sample_timers) << "the option wins";
  setenv("TWEEZERS_SAMPLE_TIMERS", "none", 1);
  try {
    parse({"t"});
    ADD_FAILURE() << "a bad value in the environment was accepted";
  } catch (const tweezers::common::CliError& e) {
    EXPECT_NE(std::string(e.what()).find("$TWEEZERS_SAMPLE_TIMERS 'none' is not dds or off"),
              std::string::npos)
        << e.what();
  }
  unsetenv("TWEEZERS_SAMPLE_TIMERS");
}
