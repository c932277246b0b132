// tweezers-bench-timer-wakes: what Fast DDS 2.9's timers cost per sample. One process, a
// writer node and a reader node (intra-process delivery: the sample goes to the reader in
// the writing thread, so no delivery thread wakes), hand/joint_state-sized samples at a
// rate, with the reader's and writer's deadline on or off and the reader tracking the
// writer's liveliness or not. Prints, per case, the context switches and the CPU time of
// every thread but the writing one (Fast DDS's timer threads, mostly) per sample.
//   tweezers-bench-timer-wakes --domain 86 --rate 1000 --seconds 3 [--role state|features|command]
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/receive_threads.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using tweezers::common::monotonic_ns;

namespace {

struct Usage {
  long long switches = 0;
  long long run_ns = 0;
};

// Context switches and CPU time of every thread of this process but the caller.
Usage others(pid_t self) {
  Usage u;
  for (const pid_t t : tr::thread_ids()) {
    if (t == self) continue;
    const std::string dir = "/proc/self/task/" + std::to_string(t);
    std::ifstream sched(dir + "/schedstat");
    long long run = 0;
    if (sched >> run) u.run_ns += run;
    std::ifstream status(dir + "/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.find("ctxt_switches:") != std::string::npos) {
        u.switches += std::stoll(line.substr(line.find(':') + 1));
      }
    }
  }
  return u;
}

struct Case {
  bool deadline;
  bool liveliness;
};

void run_case(Case c, tr::Role role, int domain, double rate, double seconds,
              tweezers::common::Logger& log) {
  const pid_t self = static_cast<pid_t>(gettid());
  tr::NodeOptions wo{.name = "timer-wakes-w", .domain_id = domain};
  tr::NodeOptions ro{.name = "timer-wakes-r", .domain_id = domain};
  tr::Node writer_node(wo, log);
  tr::Node reader_node(ro, log);
  const auto deadline = c.deadline ? std::chrono::nanoseconds(std::chrono::milliseconds(3))
                                   : std::chrono::nanoseconds(0);
  auto writer = writer_node.make_writer<msgs::JointStatePubSubType>("bench/timer_wakes", role,
                                                                    {.deadline = deadline});
  auto reader = reader_node.make_reader<msgs::JointStatePubSubType>(
      "bench/timer_wakes", role, {.deadline = deadline, .track_liveliness = c.liveliness});
  if (!writer.wait_for_matched(1, std::chrono::seconds(10))) {
    std::fprintf(stderr, "no match in 10 s\n");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  msgs::JointState js;
  const auto period = static_cast<std::uint64_t>(1e9 / rate);
  const int n = static_cast<int>(rate * seconds);
  const Usage before = others(self);
  std::uint64_t next = monotonic_ns();
  int taken = 0;
  for (int i = 0; i < n; ++i) {
    js.stamp_ns(monotonic_ns());
    writer.write(js);
    while (reader.take(js)) ++taken;
    next += period;
    tweezers::common::sleep_until_ns(next);
  }
  const Usage after = others(self);
  std::printf("%-8s %-10s %8d %8d %14.2f %14.2f\n", c.deadline ? "3 ms" : "none",
              c.liveliness ? "tracked" : "not", n, taken,
              static_cast<double>(after.switches - before.switches) / n,
              static_cast<double>(after.run_ns - before.run_ns) / 1e3 / n);
}

}  // namespace

int main(int argc, char** argv) {
  tweezers::common::Cli cli("tweezers-bench-timer-wakes",
                            "context switches and CPU of Fast DDS's timer threads per sample, "
                            "with deadlines and liveliness tracking on and off");
  cli.option("domain", "ID", "DDS domain id", "86");
  cli.option("rate", "HZ", "samples per second", "1000");
  cli.option("seconds", "S", "per case", "3");
  cli.option("role", "ROLE",
             "the topic role's profile: state (best effort, automatic liveliness), features "
             "(best effort, liveliness asserted by each write) or command (reliable)",
             "state");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log("timer-wakes");
  log.set_level(tweezers::common::LogLevel::kWarn);
  std::printf("%-8s %-10s %8s %8s %14s %14s\n", "deadline", "liveliness", "written", "taken",
              "switches/smp", "cpu_us/smp");
  const std::string role_name = cli.get("role");
  tr::Role role = tr::Role::kState;
  if (role_name == "features") {
    role = tr::Role::kFeatures;
  } else if (role_name == "command") {
    role = tr::Role::kCommand;
  } else if (role_name != "state") {
    std::fprintf(stderr, "--role '%s' is not state, features or command\n", role_name.c_str());
    return 2;
  }
  for (const Case c :
       {Case{true, true}, Case{true, false}, Case{false, true}, Case{false, false}}) {
    run_case(c, role, static_cast<int>(cli.get_int("domain")), cli.get_double("rate"),
             cli.get_double("seconds"), log);
  }
  return 0;
}
