// Polled hops (--poll-reader TOPIC@CPU): a reader whose callback runs in a thread spinning
// on one CPU gets every sample of a peer process's reliable stream, in order, in that
// thread on that CPU; the option refuses what it cannot do, naming it.
#include <gtest/gtest.h>
#include <sched.h>
#include <stdlib.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "peer_process.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/polled_reader.hpp"
#include "tests/support/test_env.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;
using tweezers::test::test_domain;

namespace {

int last_allowed_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  sched_getaffinity(0, sizeof(set), &set);
  int last = 0;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) last = c;
  }
  return last;
}

tr::NodeOptions parse(std::vector<const char*> argv) {
  tweezers::common::Cli cli("t", "t");
  tr::add_node_options(cli, "t", "");
  cli.parse_or_throw(static_cast<int>(argv.size()), argv.data());
  return tr::node_options(cli);
}

std::string refusal(const std::vector<std::string>& items) {
  try {
    tr::parse_poll_readers(items, "--poll-reader");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PolledReader, TakesEverySampleInOrderInItsThreadOnItsCpu) {
  const int domain = test_domain() + 3;
  const int cpu = last_allowed_cpu();
  tweezers::common::Logger log("test");
  tr::Node node(
      {.name = "polled-test", .domain_id = domain, .poll_readers = {{"test/sequence", cpu}}}, log);
  auto in = node.make_reader<msgs::FeaturesPubSubType>("test/sequence", tr::Role::kStatus,
                                                       {.deadline = 0ns});
  ASSERT_EQ(in.poll_cpu(), cpu);
  std::mutex state;
  std::vector<std::uint64_t> seqs;
  std::set<std::thread::id> threads;
  bool on_cpu = true;
  std::atomic<int> calls{0};
  auto polling = in.on_data([&] {
    calls.fetch_add(1);
    msgs::Features f;
    while (in.take(f)) {
      std::lock_guard lock(state);
      seqs.push_back(f.trace().frame_seq());
      threads.insert(std::this_thread::get_id());
      on_cpu = on_cpu && sched_getcpu() == cpu;
    }
  });
  constexpr int kSamples = 500;
  PeerProcess peer(
      {RUNTIME_PEER, "sequence", std::to_string(domain), std::to_string(kSamples), "1000"});
  ASSERT_TRUE(peer.started());
  const std::uint64_t end = monotonic_ns() + 30'000'000'000ULL;
  for (;;) {
    {
      std::lock_guard lock(state);
      if (seqs.size() >= kSamples || monotonic_ns() > end) break;
    }
    std::this_thread::sleep_for(5ms);
  }
  polling.clear();
  std::lock_guard lock(state);
  ASSERT_EQ(seqs.size(), static_cast<std::size_t>(kSamples)) << "samples lost or late";
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    ASSERT_EQ(seqs[i], i) << "out of order or missing at " << i;
  }
  ASSERT_EQ(threads.size(), 1u) << "every sample in the one polling thread";
  EXPECT_NE(*threads.begin(), std::this_thread::get_id());
  EXPECT_TRUE(on_cpu) << "the polling thread left CPU " << cpu;
  // It calls back when data is there (take clears the trigger), not on every spin.
  EXPECT_LE(calls.load(), 2 * kSamples + 10);
}

TEST(PolledReader, RefusesWhatItCannotDoNamingIt) {
  EXPECT_NE(refusal({"vision/features"}).find("is not TOPIC@CPU"), std::string::npos);
  EXPECT_NE(refusal({"@1"}).find("is not TOPIC@CPU"), std::string::npos);
  EXPECT_NE(refusal({"vision/features@one"}).find("CPU 'one' is not a number"), std::string::npos);
  EXPECT_NE(refusal({"vision/features@"}).find("is not a number"), std::string::npos);
  const std::string far = refusal({"vision/features@4000"});
  EXPECT_NE(far.find("CPU 4000 is not one this process may run on (allowed: "), std::string::npos)
      << far;
  EXPECT_NE(refusal({"vision/features@-1"}).find("may run on"), std::string::npos);
  EXPECT_NE(refusal({"vision/features@0", "vision/features@0"}).find("polled twice"),
            std::string::npos);
  const int cpu = last_allowed_cpu();
  if (cpu > 0) {
    EXPECT_NE(refusal({"a@" + std::to_string(cpu), "b@" + std::to_string(cpu)})
                  .find("already spins for 'a'"),
              std::string::npos);
  }
  EXPECT_EQ(refusal({}), "");
  EXPECT_TRUE(tr::parse_poll_readers({}, "x").empty());
  const auto ok = tr::parse_poll_readers({"vision/features@0"}, "--poll-reader");
  EXPECT_EQ(ok.at("vision/features"), 0);
}

TEST(PolledReader, OptionAndEnvironment) {
  EXPECT_TRUE(parse({"t"}).poll_readers.empty());
  EXPECT_EQ(parse({"t", "--poll-reader", "vision/features@0"}).poll_readers.at("vision/features"),
            0);
  EXPECT_THROW(parse({"t", "--poll-reader", "vision/features@x"}), tweezers::common::CliError);
  setenv("TWEEZERS_POLL_READERS", "vision/features@0,hand/joint_state@0", 1);
  EXPECT_THROW(parse({"t"}), tweezers::common::CliError) << "one CPU, two spinners";
  setenv("TWEEZERS_POLL_READERS", "vision/features@0", 1);
  EXPECT_EQ(parse({"t"}).poll_readers.size(), 1u);
  // The command line wins over the environment.
  EXPECT_EQ(parse({"t", "--poll-reader", "camera/frame@0"}).poll_readers.count("vision/features"),
            0u);
  unsetenv("TWEEZERS_POLL_READERS");
}

TEST(PolledReader, ATopicTheNodeDoesNotReadIsRefusedAtStart) {
  tweezers::common::Logger log("test");
  tr::Node node({.name = "polled-typo",
                 .domain_id = test_domain() + 4,
                 .poll_readers = {{"vision/featurez", 0}}},
                log);
  auto in = node.make_reader<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures);
  auto out = node.make_writer<msgs::FeaturesPubSubType>("vision/featurez", tr::Role::kFeatures);
  try {
    node.start_diagnostics();
    FAIL() << "a polled topic the node only writes was accepted";
  } catch (const tr::RuntimeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("node 'polled-typo': --poll-reader 'vision/featurez@0': the node reads "
                        "no topic 'vision/featurez' (it reads: vision/features)"),
              std::string::npos)
        << what;
  }
}
