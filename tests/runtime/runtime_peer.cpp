// The other process of the runtime's two-process tests.
//   runtime_peer echo-frames DOMAIN         takes camera/frame by loan, checks the pattern,
//                                           writes it back on echo/camera/frame by loan
//   runtime_peer features DOMAIN N RATE_HZ  writes N features at RATE_HZ, then stays
//                                           alive (silent) until SIGTERM
//   runtime_peer sequence DOMAIN N RATE_HZ  writes N features (frame_seq 0..N-1) reliably on
//                                           test/sequence at RATE_HZ, then stays alive
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  // Ends with the test even when the test dies without its destructors (a sanitizer's
  // halt, ctest's timeout kill): otherwise this peer outlives it on the test's domain.
  const pid_t parent = getppid();
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) return 1;
  if (argc < 3) {
    std::fprintf(stderr, "usage: runtime_peer echo-frames|features DOMAIN [N RATE_HZ]\n");
    return 2;
  }
  const std::string mode = argv[1];
  tweezers::common::Logger log("runtime_peer");
  tr::Node node({.name = "peer-" + mode, .domain_id = std::atoi(argv[2])}, log);
  if (mode == "echo-frames") {
    auto in = node.make_reader<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
    auto out = node.make_writer<msgs::FramePubSubType>("echo/camera/frame", tr::Role::kFrames);
    while (!shutdown.requested()) {
      if (!in.wait(std::chrono::milliseconds(50))) continue;
      in.take_loaned(
          [&](const msgs::Frame& f, const auto&) {
            msgs::Frame* echo = out.loan();
            if (echo == nullptr) {
              log.error("no loan available on the echo writer");
              return;
            }
            *echo = f;
            // Mark that this process handled it, so the test knows it was not looped back.
            echo->trace().features_pub_ns(tweezers::common::monotonic_ns());
            out.publish_loan(echo);
          },
          4);
    }
    return 0;
  }
  if (mode == "features" && argc >= 5) {
    const int n = std::atoi(argv[3]);
    const double rate = std::atof(argv[4]);
    // Offered and requested deadlines must agree (the test's reader asks for 100 ms).
    auto out = node.make_writer<msgs::FeaturesPubSubType>(
        tr::topics::kFeatures, tr::Role::kFeatures, {.deadline = std::chrono::milliseconds(100)});
    out.wait_for_matched(1, std::chrono::seconds(10));
    const auto period = std::chrono::nanoseconds(static_cast<long long>(1e9 / rate));
    msgs::Features f;
    for (int i = 0; i < n && !shutdown.requested(); ++i) {
      f.trace().frame_seq(static_cast<unsigned long long>(i));
      f.trace().features_pub_ns(tweezers::common::monotonic_ns());
      out.write(f);
      std::this_thread::sleep_for(period);
    }
    std::printf("done\n");
    std::fflush(stdout);
    while (!shutdown.wait_for(std::chrono::milliseconds(100))) {
    }
    return 0;
  }
  if (mode == "sequence" && argc >= 5) {
    // Every sample counts: reliable, 64 deep, no deadline (the status role's profile).
    const int n = std::atoi(argv[3]);
    const double rate = std::atof(argv[4]);
    auto out = node.make_writer<msgs::FeaturesPubSubType>(
        "test/sequence", tr::Role::kStatus, {.deadline = std::chrono::nanoseconds(0)});
    out.wait_for_matched(1, std::chrono::seconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the reader's side matches too
    const auto period = std::chrono::nanoseconds(static_cast<long long>(1e9 / rate));
    msgs::Features f;
    for (int i = 0; i < n && !shutdown.requested(); ++i) {
      f.trace().frame_seq(static_cast<unsigned long long>(i));
      out.write(f);
      std::this_thread::sleep_for(period);
    }
    while (!shutdown.wait_for(std::chrono::milliseconds(100))) {
    }
    return 0;
  }
  std::fprintf(stderr, "runtime_peer: unknown mode '%s'\n", mode.c_str());
  return 2;
}
