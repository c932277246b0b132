// The lifecycle host with a real Node on the test's domain: the hooks' order, system/trial
// handed to reset() before the samples that follow it, samples answered in the delivery
// thread under the host's lock, each Take mode, both paces, and a hook that throws.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/clock.hpp"
#include "common/log.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/lifecycle.hpp"
#include "runtime/shutdown.hpp"
#include "tests/support/test_env.hpp"

namespace rt = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;

namespace {

// Records what the host calls, in order; stops the host once it has seen `until` samples.
class Recorder final : public rt::LifecycleNode {
 public:
  Recorder(rt::ShutdownSignal& shutdown, rt::Take take, int until)
      : shutdown_(shutdown), take_(take), until_(until) {}

  void configure(rt::Node& node) override {
    events.push_back("configure");
    states_.emplace(
        node.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState));
  }
  void activate(rt::LifecycleHost& host) override {
    events.push_back("activate");
    host_thread_ = std::this_thread::get_id();
    const auto fn = [this](const msgs::JointState& s) { on_sample(s); };
    if (take_ == rt::Take::kEach) host.answer<rt::Take::kEach>(*states_, fn);
    if (take_ == rt::Take::kLatest) host.answer<rt::Take::kLatest>(*states_, fn);
    if (take_ == rt::Take::kLoaned) host.answer<rt::Take::kLoaned>(*states_, fn);
  }
  void reset(const msgs::TrialControl& t) override {
    events.push_back("reset " + std::to_string(t.trial_id()));
  }
  std::uint64_t tick(rt::StateLock& lock, std::uint64_t) override {
    EXPECT_TRUE(lock.owns_lock());
    ++ticks;
    return 5'000'000;  // 5 ms
  }
  void deactivate() override { events.push_back("deactivate"); }

  std::vector<std::string> events;
  std::vector<std::uint64_t> seqs;
  int ticks = 0;
  bool sample_in_host_thread = false;

 private:
  void on_sample(const msgs::JointState& s) {
    events.push_back("sample");
    seqs.push_back(s.seq());
    if (std::this_thread::get_id() == host_thread_) sample_in_host_thread = true;
    if (static_cast<int>(seqs.size()) >= until_) shutdown_.request();
  }
  rt::ShutdownSignal& shutdown_;
  rt::Take take_;
  int until_;
  std::thread::id host_thread_;
  std::optional<rt::Reader<msgs::JointStatePubSubType>> states_;
};

struct Peer {
  explicit Peer(int domain)
      : log("lifecycle-peer", tweezers::common::LogLevel::kWarn),
        node({.name = "lifecycle_peer", .domain_id = domain}, log),
        trials(
            node.make_writer<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents)),
        states(node.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState,
                                                            rt::Role::kState)) {}
  bool matched() { return trials.wait_for_matched(1, 10s) && states.wait_for_matched(1, 10s); }
  void trial(std::uint64_t id) {
    msgs::TrialControl t;
    t.command(msgs::TRIAL_START);
    t.trial_id(id);
    trials.write(t);
  }
  void state(std::uint64_t seq) {
    msgs::JointState s;
    s.seq(seq);
    states.write(s);
  }
  tweezers::common::Logger log;
  rt::Node node;
  rt::Writer<msgs::TrialControlPubSubType> trials;
  rt::Writer<msgs::JointStatePubSubType> states;
};

// Runs the host in a thread; the peer sends a trial start, then samples, until the
// recorder has its `until` samples or 20 s pass.
struct Record {
  std::vector<std::string> events;
  std::vector<std::uint64_t> seqs;
  int ticks = 0;
  bool sample_in_host_thread = false;
};

Record run_exchange(rt::Take take, rt::LifecycleOptions options, int until) {
  tweezers::common::Logger log("lifecycle-test", tweezers::common::LogLevel::kWarn);
  rt::ShutdownSignal shutdown;
  const int domain = tweezers::test::test_domain();
  rt::LifecycleHost host({.name = "lifecycle_host", .domain_id = domain}, log, shutdown, options);
  // After the host: its readers go before the host's participant.
  Recorder recorder(shutdown, take, until);
  std::thread peer_thread([&] {
    Peer peer(domain);
    if (!peer.matched()) {
      ADD_FAILURE() << "the host's readers did not match";
      shutdown.request();
      return;
    }
    peer.trial(42);
    // The trial message before the samples, so the first delivery takes it first.
    std::this_thread::sleep_for(200ms);
    const auto end = std::chrono::steady_clock::now() + 20s;
    for (std::uint64_t seq = 1; !shutdown.requested() && std::chrono::steady_clock::now() < end;
         ++seq) {
      peer.state(seq);
      std::this_thread::sleep_for(20ms);
    }
    shutdown.request();
  });
  EXPECT_EQ(host.run(recorder), 0);
  peer_thread.join();
  return {recorder.events, recorder.seqs, recorder.ticks, recorder.sample_in_host_thread};
}

class LifecycleTake : public ::testing::TestWithParam<rt::Take> {};

TEST_P(LifecycleTake, HooksRunInOrderAndTheTrialComesBeforeItsSamples) {
  const Record rec = run_exchange(GetParam(), {.first_wait = 10ms}, 5);
  const Record* r = &rec;
  ASSERT_GE(r->seqs.size(), 5u);
  ASSERT_GE(r->events.size(), 4u);
  EXPECT_EQ(r->events.front(), "configure");
  EXPECT_EQ(r->events[1], "activate");
  EXPECT_EQ(r->events.back(), "deactivate");
  // The start reached reset() before any sample was answered.
  std::size_t reset_at = 0, first_sample = 0;
  for (std::size_t i = 0; i < r->events.size(); ++i) {
    if (r->events[i] == "reset 42" && reset_at == 0) reset_at = i;
    if (r->events[i] == "sample" && first_sample == 0) first_sample = i;
  }
  EXPECT_GT(reset_at, 0u);
  EXPECT_LT(reset_at, first_sample);
  for (std::size_t i = 1; i < r->seqs.size(); ++i) EXPECT_GT(r->seqs[i], r->seqs[i - 1]);
  EXPECT_GT(r->ticks, 0);
  EXPECT_FALSE(r->sample_in_host_thread) << "samples are answered in the delivery thread";
}

INSTANTIATE_TEST_SUITE_P(Takes, LifecycleTake,
                         ::testing::Values(rt::Take::kEach, rt::Take::kLatest, rt::Take::kLoaned));

// Periodic pace: tick() runs at the absolute times it returns.
class Metronome final : public rt::LifecycleNode {
 public:
  explicit Metronome(rt::ShutdownSignal& shutdown) : shutdown_(shutdown) {}
  void configure(rt::Node&) override {}
  void activate(rt::LifecycleHost&) override {}
  void reset(const msgs::TrialControl&) override {}
  std::uint64_t tick(rt::StateLock& lock, std::uint64_t now) override {
    lock.unlock();  // a tick may return without the lock
    if (first_ == 0) first_ = next_ = now;
    if (++ticks == 20) shutdown_.request();
    last_ = now;
    next_ += 2'000'000;
    return next_;
  }
  int ticks = 0;
  std::uint64_t first_ = 0, last_ = 0, next_ = 0;

 private:
  rt::ShutdownSignal& shutdown_;
};

TEST(Lifecycle, APeriodicHostTicksAtTheTimesTheNodeAsks) {
  tweezers::common::Logger log("lifecycle-test", tweezers::common::LogLevel::kWarn);
  rt::ShutdownSignal shutdown;
  rt::LifecycleOptions options;
  options.pace = rt::LifecycleOptions::Pace::kPeriodic;
  rt::LifecycleHost host(
      {.name = "lifecycle_metronome", .domain_id = tweezers::test::test_domain()}, log, shutdown,
      options);
  Metronome m(shutdown);
  EXPECT_EQ(host.run(m), 0);
  EXPECT_EQ(m.ticks, 20);
  // 19 periods of 2 ms: never early, and (on a loaded machine) not more than 1 s late.
  EXPECT_GE(m.last_ - m.first_, 19u * 2'000'000u);
  EXPECT_LT(m.last_ - m.first_, 1'000'000'000u);
}

// A node whose own writes come back to its own answered reader in-process, in the
// writing thread, as composed nodes close the lockstep loop: tick() writes sample 1
// under the lock, and each answer writes the next. The host answers them after the hook
// that wrote them returns, in its thread, one at a time: never nested, never locking the
// state lock twice (which would deadlock, or with priority inheritance abort).
class Echo final : public rt::LifecycleNode {
 public:
  Echo(rt::ShutdownSignal& shutdown, int chain) : shutdown_(shutdown), chain_(chain) {}
  void configure(rt::Node& node) override {
    states_.emplace(
        node.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState));
    writer_.emplace(
        node.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState));
  }
  void activate(rt::LifecycleHost& host) override {
    host_thread_ = std::this_thread::get_id();
    host.answer<rt::Take::kEach>(*states_, [this](const msgs::JointState& s) { on_sample(s); });
  }
  void reset(const msgs::TrialControl&) override {}
  std::uint64_t tick(rt::StateLock& lock, std::uint64_t) override {
    EXPECT_TRUE(lock.owns_lock());
    if (!started_ && writer_->matched() > 0) {
      started_ = true;
      write(1);
    }
    return 5'000'000;
  }
  std::vector<std::uint64_t> seqs;
  int deepest = 0;
  int in_host_thread = 0;

 private:
  void write(std::uint64_t seq) {
    msgs::JointState s;
    s.seq(seq);
    ++depth_;
    writer_->write(s);
    --depth_;
  }
  void on_sample(const msgs::JointState& s) {
    deepest = std::max(deepest, depth_);
    if (std::this_thread::get_id() == host_thread_) ++in_host_thread;
    seqs.push_back(s.seq());
    if (static_cast<int>(s.seq()) >= chain_) {
      shutdown_.request();
      return;
    }
    write(s.seq() + 1);
  }
  rt::ShutdownSignal& shutdown_;
  int chain_;
  bool started_ = false;
  int depth_ = 0;
  std::thread::id host_thread_;
  std::optional<rt::Reader<msgs::JointStatePubSubType>> states_;
  std::optional<rt::Writer<msgs::JointStatePubSubType>> writer_;
};

TEST(Lifecycle, ASampleItsOwnWriteDeliversInProcessIsAnsweredAfterTheWriteNotInsideIt) {
  tweezers::common::Logger log("lifecycle-test", tweezers::common::LogLevel::kWarn);
  rt::ShutdownSignal shutdown;
  // The project's profiles ($FASTRTPS_DEFAULT_PROFILES_FILE in the suite): intra-process
  // delivery of user data (USER_DATA_ONLY).
  rt::LifecycleHost host({.name = "lifecycle_echo", .domain_id = tweezers::test::test_domain()},
                         log, shutdown, {.first_wait = 10ms});
  constexpr int kChain = 300;
  Echo echo(shutdown, kChain);
  std::thread watchdog([&] {
    for (int i = 0; i < 300 && !shutdown.requested(); ++i) std::this_thread::sleep_for(100ms);
    shutdown.request();
  });
  EXPECT_EQ(host.run(echo), 0);
  watchdog.join();
  ASSERT_EQ(echo.seqs.size(), static_cast<std::size_t>(kChain)) << "the chain stopped";
  for (int i = 0; i < kChain; ++i) EXPECT_EQ(echo.seqs[static_cast<std::size_t>(i)], i + 1u);
  // In-process delivery ran every answer in the host's thread, none inside a write.
  EXPECT_EQ(echo.in_host_thread, kChain);
  EXPECT_EQ(echo.deepest, 0);
}

class Thrower final : public rt::LifecycleNode {
 public:
  void configure(rt::Node&) override {}
  void activate(rt::LifecycleHost&) override { throw std::runtime_error("activate failed"); }
  void reset(const msgs::TrialControl&) override {}
  std::uint64_t tick(rt::StateLock&, std::uint64_t) override { return 0; }
  void deactivate() override { deactivated = true; }
  bool deactivated = false;
};

TEST(Lifecycle, AHookThatThrowsEndsTheRunWithItsError) {
  tweezers::common::Logger log("lifecycle-test", tweezers::common::LogLevel::kOff);
  rt::ShutdownSignal shutdown;
  rt::LifecycleHost host({.name = "lifecycle_thrower", .domain_id = tweezers::test::test_domain()},
                         log, shutdown);
  Thrower t;
  EXPECT_THROW(
      {
        try {
          host.run(t);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "activate failed");
          throw;
        }
      },
      std::runtime_error);
  EXPECT_FALSE(t.deactivated);
}

}  // namespace
