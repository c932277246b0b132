// tweezers-roundtrip: sends samples of every topic type through the runtime to an echo
// process (this binary with --echo, started here) and back, and reports the round-trip
// latency per topic. It proves the IDL types, the QoS profiles and the transports
// (data-sharing loans for frames) work between two processes.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/run_main.hpp"
#include "common/stats.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using tweezers::common::monotonic_ns;

namespace {

// Each type carries the send time in a field the echo side does not touch.
template <class T>
std::uint64_t& stamp_of(T& s);
template <>
std::uint64_t& stamp_of(msgs::Frame& s) {
  return s.trace().exposure_ns();
}
template <>
std::uint64_t& stamp_of(msgs::Features& s) {
  return s.trace().exposure_ns();
}
template <>
std::uint64_t& stamp_of(msgs::JointState& s) {
  return s.stamp_ns();
}
template <>
std::uint64_t& stamp_of(msgs::JointCommand& s) {
  return s.trace().exposure_ns();
}
template <>
std::uint64_t& stamp_of(msgs::ServoStatus& s) {
  return s.stamp_ns();
}
template <>
std::uint64_t& stamp_of(msgs::GroundTruth& s) {
  return s.step();
}
template <>
std::uint64_t& stamp_of(msgs::Diagnostics& s) {
  return s.stamp_ns();
}
template <>
std::uint64_t& stamp_of(msgs::TrialControl& s) {
  return s.stamp_ns();
}
template <>
std::uint64_t& stamp_of(msgs::EStop& s) {
  return s.stamp_ns();
}

struct TopicResult {
  std::string topic;
  bool loaned = false;
  int sent = 0;
  std::vector<double> rtt_us;
};

template <class PST>
TopicResult ping(tr::Node& node, const std::string& topic, tr::Role role, int count,
                 std::chrono::milliseconds period) {
  using T = typename PST::type;
  TopicResult result{topic, false, 0, {}};
  auto writer = node.make_writer<PST>(topic, role);
  auto reader = node.make_reader<PST>("echo/" + topic, role);
  if (!writer.wait_for_matched(1, std::chrono::seconds(10)) ||
      !reader.wait_for_matched(1, std::chrono::seconds(10))) {
    return result;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  auto sample = std::make_unique<T>();
  for (int i = 0; i < count; ++i) {
    T* loaned = writer.loan();
    if (loaned != nullptr) {
      result.loaned = true;
      if constexpr (std::is_same_v<T, msgs::Frame>) {
        loaned->width(1280);
        loaned->height(1024);
        loaned->data()[static_cast<std::size_t>(i) % loaned->data().size()] = 0x5a;
      }
      stamp_of(*loaned) = monotonic_ns();
      writer.publish_loan(loaned);
    } else {
      stamp_of(*sample) = monotonic_ns();
      writer.write(*sample);
    }
    ++result.sent;
    const std::uint64_t deadline = monotonic_ns() + 200'000'000ULL;
    bool got = false;
    while (!got && monotonic_ns() < deadline) {
      reader.wait(std::chrono::milliseconds(20));
      reader.take_loaned(
          [&](const T& echo, const auto&) {
            result.rtt_us.push_back(
                static_cast<double>(monotonic_ns() - stamp_of(const_cast<T&>(echo))) / 1e3);
            got = true;
          },
          8);
    }
    std::this_thread::sleep_for(period);
  }
  return result;
}

template <class PST>
void echo(tr::Node& node, const std::string& topic, tr::Role role,
          std::vector<std::function<void()>>& pumps, std::vector<std::shared_ptr<void>>& keep) {
  using T = typename PST::type;
  auto reader = std::make_shared<tr::Reader<PST>>(node.make_reader<PST>(topic, role));
  auto writer = std::make_shared<tr::Writer<PST>>(node.make_writer<PST>("echo/" + topic, role));
  keep.push_back(reader);
  keep.push_back(writer);
  pumps.push_back([reader, writer] {
    reader->take_loaned(
        [&](const T& in, const auto&) {
          if (T* out = writer->loan()) {
            *out = in;
            writer->publish_loan(out);
          } else {
            writer->write(in);
          }
        },
        8);
  });
}

template <class Fn>
void for_each_topic(Fn&& fn) {
  fn.template operator()<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames);
  fn.template operator()<msgs::FeaturesPubSubType>(tr::topics::kFeatures, tr::Role::kFeatures);
  fn.template operator()<msgs::JointStatePubSubType>(tr::topics::kJointState, tr::Role::kState);
  fn.template operator()<msgs::JointCommandPubSubType>(tr::topics::kJointCommand,
                                                       tr::Role::kCommand);
  fn.template operator()<msgs::ServoStatusPubSubType>(tr::topics::kServoStatus, tr::Role::kStatus);
  fn.template operator()<msgs::GroundTruthPubSubType>(tr::topics::kGroundTruth, tr::Role::kStatus);
  fn.template operator()<msgs::DiagnosticsPubSubType>("ping/diagnostics", tr::Role::kDiagnostics);
  fn.template operator()<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents);
  fn.template operator()<msgs::EStopPubSubType>(tr::topics::kEStop, tr::Role::kEvents);
}

int run_echo(tr::Node& node, tr::ShutdownSignal& shutdown) {
  std::vector<std::function<void()>> pumps;
  std::vector<std::shared_ptr<void>> keep;
  for_each_topic([&]<class PST>(const std::string& topic, tr::Role role) {
    echo<PST>(node, topic, role, pumps, keep);
  });
  while (!shutdown.requested()) {
    for (auto& p : pumps) p();
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  tweezers::common::Cli cli("tweezers-roundtrip",
                            "Round trip of every topic type through the runtime between this "
                            "process and an echo process it starts; prints latency per topic.");
  tr::add_node_options(cli, "roundtrip", "");
  cli.option("count", "N", "samples per topic", "200");
  cli.option("period-ms", "MS", "pause between samples", "1");
  cli.flag("json", "print the results as JSON");
  cli.flag("echo", "run as the echo side (started by the measuring side)");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log(cli.has("echo") ? "roundtrip-echo" : "roundtrip");
  // An option value refused after parsing (--domain, --log-level) exits 1 here, not 2.
  return tweezers::common::run_main(log, {.usage = 1}, [&]() -> int {
    tr::configure_logger(cli, log);
    tr::NodeOptions options = tr::node_options(cli);
    if (cli.has("echo")) {
      options.name += "-echo";
      tr::Node node(options, log);
      return run_echo(node, shutdown);
    }
    const int count = static_cast<int>(cli.get_int("count"));
    if (count < 1) throw tweezers::common::CliError("--count must be at least 1");
    const auto period = std::chrono::milliseconds(cli.get_int("period-ms"));

    // The echo side is a second process: same binary, same domain and profiles.
    std::vector<std::string> args = {"/proc/self/exe", "--echo", "--domain",
                                     std::to_string(options.domain_id)};
    if (!options.qos_file.empty()) {
      args.push_back("--qos");
      args.push_back(options.qos_file);
    }
    const pid_t child = tweezers::common::spawn_process(args);
    std::vector<TopicResult> results;
    {
      tr::Node node(options, log);
      for_each_topic([&]<class PST>(const std::string& topic, tr::Role role) {
        if (shutdown.requested()) return;
        if (!cli.has("json")) std::fprintf(stderr, "  %-20s ...\r", topic.c_str());
        results.push_back(ping<PST>(node, topic, role, count, period));
      });
    }
    kill(child, SIGTERM);
    int status = 0;
    waitpid(child, &status, 0);

    bool ok = true;
    tweezers::common::JsonWriter j;
    j.begin_object().key("domain").value(options.domain_id).key("topics").begin_array();
    if (!cli.has("json")) {
      std::printf("%-20s %6s %6s %6s %10s %10s %10s\n", "topic", "path", "sent", "echoed",
                  "p50 [us]", "p99 [us]", "max [us]");
    }
    for (const auto& r : results) {
      const auto s = tweezers::common::summarize(r.rtt_us);
      ok = ok && s.count == static_cast<std::size_t>(r.sent) && r.sent > 0;
      if (cli.has("json")) {
        j.begin_object().key("topic").value(r.topic).key("loaned").value(r.loaned);
        j.key("sent").value(r.sent).key("echoed").value(s.count);
        j.key("rtt_p50_us")
            .value(s.p50)
            .key("rtt_p99_us")
            .value(s.p99)
            .key("rtt_max_us")
            .value(s.max);
        j.end_object();
      } else {
        std::printf("%-20s %6s %6d %6zu %10.1f %10.1f %10.1f\n", r.topic.c_str(),
                    r.loaned ? "loan" : "copy", r.sent, s.count, s.p50, s.p99, s.max);
      }
    }
    j.end_array().key("ok").value(ok).end_object();
    if (cli.has("json")) std::puts(j.str().c_str());
    if (!ok) log.error("some samples did not come back (see the table)");
    return ok ? 0 : 1;
  });
}
