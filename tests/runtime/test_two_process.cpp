// Real writers and readers across two processes.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "peer_process.hpp"
#include "runtime/node.hpp"
#include "tests/support/test_env.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace std::chrono_literals;
using tweezers::common::monotonic_ns;

using tweezers::test::test_domain;

namespace {

std::uint8_t pattern(std::uint64_t seq, std::size_t i) {
  return static_cast<std::uint8_t>((i * 31u + seq * 7u) & 0xffu);
}

}  // namespace

TEST(TwoProcess, FullFrameRoundTripByLoan) {
  const int domain = test_domain();
  PeerProcess peer({RUNTIME_PEER, "echo-frames", std::to_string(domain)});
  ASSERT_TRUE(peer.started());
  tweezers::common::Logger log("test");
  tr::Node node({.name = "frame-test", .domain_id = domain}, log);
  auto out = node.make_writer<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
  auto in = node.make_reader<msgs::FramePubSubType>("echo/camera/frame", tr::Role::kFrames);
  ASSERT_TRUE(out.wait_for_matched(1, 20s));
  ASSERT_TRUE(in.wait_for_matched(1, 20s));
  std::this_thread::sleep_for(100ms);

  constexpr std::size_t kBytes = 1280u * 1024u;
  int verified = 0;
  for (std::uint64_t seq = 1; seq <= 20; ++seq) {
    msgs::Frame* f = out.loan();
    ASSERT_NE(f, nullptr) << "plain Frame type must be loanable";
    f->trace().frame_seq(seq);
    f->width(1280);
    f->height(1024);
    for (std::size_t i = 0; i < kBytes; ++i) f->data()[i] = pattern(seq, i);
    ASSERT_TRUE(out.publish_loan(f));
    const std::uint64_t deadline = monotonic_ns() + 2'000'000'000ULL;
    bool got = false;
    while (!got && monotonic_ns() < deadline) {
      in.wait(50ms);
      in.take_loaned(
          [&](const msgs::Frame& echo, const auto&) {
            if (echo.trace().frame_seq() != seq) return;
            got = true;
            EXPECT_EQ(echo.width(), 1280);
            EXPECT_EQ(echo.height(), 1024);
            EXPECT_NE(echo.trace().features_pub_ns(), 0u) << "not echoed by the peer";
            std::size_t bad = 0;
            for (std::size_t i = 0; i < kBytes; ++i) bad += echo.data()[i] != pattern(seq, i);
            EXPECT_EQ(bad, 0u);
          },
          4);
    }
    verified += got;
    std::this_thread::sleep_for(5ms);
  }
  // Best effort: allow a rare loss, but the path must work.
  EXPECT_GE(verified, 18);
}

TEST(TwoProcess, SilentWriterIsADeadlineMissCountedInDiagnostics) {
  const int domain = test_domain() + 1;
  tweezers::common::Logger log("test");
  const auto deadline = 100ms;
  tr::Node node({.name = "deadline-test", .domain_id = domain}, log);
  auto in = node.make_reader<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures,
                                                       {.deadline = deadline});
  node.start_diagnostics(nullptr, 100ms);
  tr::Node observer({.name = "observer", .domain_id = domain}, log);
  auto diag = observer.make_reader<msgs::DiagnosticsPubSubType>(tr::topics::kDiagnostics,
                                                                tr::Role::kDiagnostics);

  PeerProcess peer({RUNTIME_PEER, "features", std::to_string(domain), "40", "100"});
  ASSERT_TRUE(peer.started());

  // Receive the burst; remember when the last sample came.
  msgs::Features f;
  std::uint64_t last_rx = 0;
  int received = 0;
  const std::uint64_t end = monotonic_ns() + 20'000'000'000ULL;
  while (monotonic_ns() < end) {
    if (in.wait(20ms)) {
      while (in.take(f)) {
        ++received;
        last_rx = monotonic_ns();
      }
    }
    if (received > 0 && monotonic_ns() - last_rx > 400'000'000ULL) break;  // writer went silent
  }
  ASSERT_GT(received, 30);
  const std::uint64_t misses_before = in.health().deadline_missed_at(tr::gap_clock_ns());
  // Misses during the burst would mean the deadline is too tight for this machine;
  // the silence after it must be seen as a miss within two periods.
  std::uint64_t first_miss_ns = 0;
  // Poll the counter history: the loop above ran past the silence, so the miss must have
  // been counted by now; measure when it first appeared relative to the last sample by
  // waiting for one more miss from a fresh silence window.
  EXPECT_GE(misses_before, 1u) << "no deadline miss after the writer went silent";
  const std::uint64_t t0 = monotonic_ns();
  while (monotonic_ns() - t0 < 2'000'000'000ULL) {
    if (in.health().deadline_missed_at(tr::gap_clock_ns()) > misses_before) {
      first_miss_ns = monotonic_ns() - t0;
      break;
    }
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_NE(first_miss_ns, 0u) << "deadline misses stopped being counted during silence";
  EXPECT_LE(first_miss_ns,
            2 * static_cast<std::uint64_t>(std::chrono::nanoseconds(deadline).count()));

  // The count reaches system/diagnostics.
  bool seen = false;
  msgs::Diagnostics d;
  const std::uint64_t diag_end = monotonic_ns() + 5'000'000'000ULL;
  while (!seen && monotonic_ns() < diag_end) {
    if (!diag.wait(100ms)) continue;
    while (diag.take(d)) {
      if (std::string(d.node().c_str()) != "deadline-test") continue;
      for (const auto& t : d.topics()) {
        if (std::string(t.topic().c_str()) == "r:vision/features" && t.deadline_missed() >= 1) {
          seen = true;
        }
      }
    }
  }
  EXPECT_TRUE(seen) << "deadline misses not reported on system/diagnostics";
}

// Reader::on_data: the callback runs in Fast DDS's delivery thread, not the test's, for
// every sample of a peer process's stream; it may take the samples and lock state the
// test thread also locks (the servo's pattern); clearing the callback stops the calls.
TEST(TwoProcess, OnDataTakesEverySampleInTheDeliveryThread) {
  const int domain = test_domain() + 2;
  tweezers::common::Logger log("test");
  tr::Node node({.name = "on-data-test", .domain_id = domain}, log);
  auto in = node.make_reader<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures,
                                                       {.deadline = 100ms});
  std::mutex state;
  std::vector<std::uint64_t> seqs;
  bool foreign_thread = true;
  std::atomic<int> calls{0};
  const auto test_thread = std::this_thread::get_id();
  auto callback = in.on_data([&] {
    calls.fetch_add(1);
    msgs::Features f;
    while (in.take(f)) {
      std::lock_guard lock(state);
      seqs.push_back(f.trace().frame_seq());
      foreign_thread = foreign_thread && std::this_thread::get_id() != test_thread;
    }
  });

  constexpr int kSamples = 400;
  constexpr std::size_t kBeforeClear = 100;
  PeerProcess peer(
      {RUNTIME_PEER, "features", std::to_string(domain), std::to_string(kSamples), "500"});
  ASSERT_TRUE(peer.started());
  const std::uint64_t end = monotonic_ns() + 20'000'000'000ULL;
  for (;;) {
    {
      std::lock_guard lock(state);  // the test thread holds the state, as a node's would
      if (seqs.size() >= kBeforeClear || monotonic_ns() > end) break;
    }
    std::this_thread::sleep_for(1ms);
  }
  callback.clear();  // mid-stream: the peer goes on writing for ~0.6 s
  const int calls_at_clear = calls.load();
  std::size_t taken_at_clear = 0;
  {
    std::lock_guard lock(state);
    taken_at_clear = seqs.size();
    ASSERT_GE(taken_at_clear, kBeforeClear);
    // In order (the first few may go before the peer's writer saw this reader match).
    for (std::size_t i = 1; i < seqs.size(); ++i) {
      EXPECT_GT(seqs[i], seqs[i - 1]) << "out of order at " << i;
    }
    EXPECT_TRUE(foreign_thread) << "the callback ran in the thread that set it";
  }
  std::this_thread::sleep_for(1500ms);  // the rest of the stream arrives, unread
  EXPECT_EQ(calls.load(), calls_at_clear) << "called after the callback was cleared";
  {
    std::lock_guard lock(state);
    EXPECT_EQ(seqs.size(), taken_at_clear);
  }
  msgs::Features last;
  ASSERT_TRUE(in.take(last)) << "samples after the clear must stay in the reader";
  EXPECT_EQ(last.trace().frame_seq(), static_cast<std::uint64_t>(kSamples - 1));
}
