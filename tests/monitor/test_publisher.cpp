// A tiny publisher for the monitor's integration test: vision/features and
// hand/joint_state at a fixed rate with synthetic trace stamps (known stage latencies),
// then a pause of no samples, then the rate again until SIGTERM (so the monitor can
// be stopped while the writers are still alive).
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/loop.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"

namespace runtime = tweezers::runtime;
namespace msgs = tweezers::msgs;
using tweezers::common::monotonic_ns;

namespace {

// The samples of frame seq published at now, with the stage stamps the test expects.
template <class Writer>
void write_features(Writer& features, std::uint64_t seq, std::uint64_t now) {
  msgs::Features f;
  f.trace().frame_seq(seq);
  f.trace().exposure_ns(now - 300'000);
  f.trace().frame_pub_ns(now - 200'000);
  f.trace().features_pub_ns(now);
  features.write(f);
}

template <class Writer>
void write_frame(Writer& frames, std::uint64_t seq, std::uint64_t now) {
  // Only the header matters to the monitor; the pixels stay as loaned.
  if (msgs::Frame* frame = frames.loan()) {
    frame->trace().frame_seq(seq);
    frame->trace().exposure_ns(now - 300'000);
    frame->trace().frame_pub_ns(now - 200'000);
    frame->width(1280);
    frame->height(1024);
    frames.publish_loan(frame);
  }
}

template <class Writer>
void write_state(Writer& state, std::uint64_t seq, std::uint64_t now) {
  msgs::JointState s;
  s.seq(seq);
  s.stamp_ns(now);
  s.last_applied().frame_seq(seq);
  s.last_applied().exposure_ns(now - 800'000);
  s.last_applied().frame_pub_ns(now - 700'000);
  s.last_applied().features_pub_ns(now - 500'000);
  s.last_applied().command_pub_ns(now - 100'000);
  s.last_applied().applied_ns(now);
  state.write(s);
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ShutdownSignal shutdown;
  tweezers::common::Cli cli("monitor-test-publisher",
                            "Publishes features and joint states at a rate, pauses, resumes.");
  runtime::add_node_options(cli, "test-publisher", "");
  cli.option("rate", "HZ", "samples per second on each topic", "500");
  cli.option("run-s", "S", "seconds of samples before the pause", "1");
  cli.option("max-s", "S", "stop after this many seconds of samples after the pause", "60");
  cli.option("pause-ms", "MS", "the pause", "200");
  cli.flag("frames", "also publish camera/frame (1280x1024, by loan) with the same deadline");
  cli.option("deadline-ms", "MS", "offered deadline of the features writer", "4");
  cli.option("state-deadline-ms", "MS",
             "offered deadline of the joint-state writer (default: --deadline-ms)");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log("test-publisher");
  try {
    runtime::configure_logger(cli, log);
    const double rate = cli.get_double("rate");
    const double run_s = cli.get_double("run-s");
    const auto pause = std::chrono::milliseconds(cli.get_int("pause-ms"));
    const auto deadline =
        std::chrono::microseconds(static_cast<long long>(cli.get_double("deadline-ms") * 1e3));
    const auto state_deadline = cli.has("state-deadline-ms")
                                    ? std::chrono::microseconds(static_cast<long long>(
                                          cli.get_double("state-deadline-ms") * 1e3))
                                    : deadline;
    if (rate <= 0.0 || run_s <= 0.0) throw tweezers::common::CliError("--rate and --run-s > 0");
    runtime::Node node(runtime::node_options(cli), log);
    auto features = node.make_writer<msgs::FeaturesPubSubType>(
        runtime::topics::kFeatures, runtime::Role::kFeatures, {.deadline = deadline});
    std::optional<runtime::Writer<msgs::FramePubSubType>> frames;
    if (cli.has("frames")) {
      frames.emplace(node.make_writer<msgs::FramePubSubType>(
          runtime::topics::kFrame, runtime::Role::kFrames, {.deadline = deadline}));
    }
    auto state = node.make_writer<msgs::JointStatePubSubType>(
        runtime::topics::kJointState, runtime::Role::kState, {.deadline = state_deadline});
    node.start_diagnostics();
    if (!features.wait_for_matched(1, std::chrono::seconds(10)) ||
        !state.wait_for_matched(1, std::chrono::seconds(10))) {
      log.error("no reader matched within 10 s");
      return 1;
    }
    std::uint64_t seq = 0;
    const double max_s = cli.get_double("max-s");
    const auto burst = [&](double seconds) {
      runtime::PeriodicLoop loop(std::chrono::nanoseconds(static_cast<long long>(1e9 / rate)));
      const std::uint64_t end = monotonic_ns() + static_cast<std::uint64_t>(seconds * 1e9);
      loop.run([&] { return !shutdown.requested() && monotonic_ns() < end; },
               [&](std::uint64_t now) {
                 ++seq;
                 write_features(features, seq, now);
                 if (frames) write_frame(*frames, seq, now);
                 write_state(state, seq, now);
               });
    };
    burst(run_s);
    std::this_thread::sleep_for(pause);
    std::printf("resumed after %llu\n", static_cast<unsigned long long>(seq));
    std::fflush(stdout);
    burst(max_s);
    node.publish_diagnostics();
    std::printf("{\"sent\":%llu}\n", static_cast<unsigned long long>(seq));
    return 0;
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 1;
  }
}
