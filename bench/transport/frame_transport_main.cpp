// tweezers-bench-frames: 1280x1024 mono8 frames between two processes at a fixed rate,
// by data-sharing loans (zero copy) and by the copy path (write()/take() through the
// shared-memory transport), reporting latency (frame written -> taken by the reader)
// p50/p99/max and lost frames. The reader is this binary with --reader, started here.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.hpp"
#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/provenance.hpp"
#include "common/stats.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/loop.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"

namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using tweezers::common::monotonic_ns;

namespace {

constexpr std::uint16_t kWidth = 1280;
constexpr std::uint16_t kHeight = 1024;

tr::EntityOverrides overrides(bool loan) {
  tr::EntityOverrides o;
  o.data_sharing = loan;  // the copy path goes through the SHM transport
  return o;
}

// Reader side: takes frames until SIGTERM, then prints one JSON line with the latencies.
int run_reader(tr::Node& node, bool loan, tr::ShutdownSignal& shutdown) {
  auto in = node.make_reader<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames,
                                                    overrides(loan));
  std::vector<double> latency_us;
  latency_us.reserve(200000);
  std::uint64_t first_seq = 0, last_seq = 0, received = 0;
  auto frame = std::make_unique<msgs::Frame>();
  auto on_frame = [&](const msgs::Frame& f) {
    const std::uint64_t now = monotonic_ns();
    latency_us.push_back(static_cast<double>(now - f.trace().frame_pub_ns()) / 1e3);
    if (received == 0) first_seq = f.trace().frame_seq();
    last_seq = f.trace().frame_seq();
    ++received;
  };
  std::printf("ready\n");
  std::fflush(stdout);
  while (!shutdown.requested()) {
    if (!in.wait(std::chrono::milliseconds(20))) continue;
    if (loan) {
      in.take_loaned([&](const msgs::Frame& f, const auto&) { on_frame(f); }, 8);
    } else {
      while (in.take(*frame)) on_frame(*frame);
    }
  }
  const auto s = tweezers::common::summarize(latency_us);
  tweezers::common::JsonWriter j;
  j.begin_object().key("received").value(received).key("first_seq").value(first_seq);
  j.key("last_seq").value(last_seq).key("p50_us").value(s.p50).key("p99_us").value(s.p99);
  j.key("max_us").value(s.max).key("samples_lost").value(in.health().samples_lost.load());
  j.end_object();
  std::printf("%s\n", j.str().c_str());
  std::fflush(stdout);
  return 0;
}

struct RunResult {
  std::string path;
  double rate_hz = 0;
  std::uint64_t sent = 0;
  std::string reader_json;
};

RunResult run_writer(const std::string& self, const tr::NodeOptions& base, bool loan,
                     double rate_hz, double seconds, tweezers::common::Logger& log) {
  RunResult r{loan ? "loan" : "copy", rate_hz, 0, ""};
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> args = {self,     "--reader", "--domain", std::to_string(base.domain_id),
                                   "--path", r.path};
  if (!base.qos_file.empty()) {
    args.push_back("--qos");
    args.push_back(base.qos_file);
  }
  const pid_t child = tweezers::common::spawn_process(args, {.stdout_fd = pipe_fds[1]});
  close(pipe_fds[1]);
  FILE* from_reader = fdopen(pipe_fds[0], "r");
  char line[4096];
  if (std::fgets(line, sizeof line, from_reader) == nullptr) {
    throw std::runtime_error("the reader process did not start");
  }

  {
    tr::NodeOptions o = base;
    o.name = "bench-writer";
    tr::Node node(o, log);
    auto out = node.make_writer<msgs::FramePubSubType>(tr::topics::kFrame, tr::Role::kFrames,
                                                       overrides(loan));
    if (!out.wait_for_matched(1, std::chrono::seconds(20))) {
      throw std::runtime_error("the reader did not match");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    auto copy = std::make_unique<msgs::Frame>();
    copy->width(kWidth);
    copy->height(kHeight);
    tr::PeriodicLoop loop(std::chrono::nanoseconds(static_cast<long long>(1e9 / rate_hz)));
    const auto total = static_cast<std::uint64_t>(rate_hz * seconds);
    std::uint64_t seq = 0;
    loop.run([&] { return seq < total; },
             [&](std::uint64_t) {
               ++seq;
               msgs::Frame* f = loan ? out.loan() : copy.get();
               if (f == nullptr) return;  // pool exhausted: the reader will see the gap
               f->width(kWidth);
               f->height(kHeight);
               f->data()[seq % (std::size_t{kWidth} * kHeight)] = static_cast<std::uint8_t>(seq);
               f->trace().frame_seq(seq);
               f->trace().frame_pub_ns(monotonic_ns());
               if (loan) {
                 out.publish_loan(f);
               } else {
                 out.write(*f);
               }
             });
    r.sent = seq;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  kill(child, SIGTERM);
  if (std::fgets(line, sizeof line, from_reader) != nullptr) r.reader_json = line;
  while (!r.reader_json.empty() && (r.reader_json.back() == '\n')) r.reader_json.pop_back();
  fclose(from_reader);
  int status = 0;
  waitpid(child, &status, 0);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  tweezers::common::Cli cli("tweezers-bench-frames",
                            "Frame transport benchmark: 1280x1024 frames between two processes, "
                            "data-sharing loans against the copy path.");
  tr::add_node_options(cli, "bench-frames", "");
  cli.option("rates", "HZ,HZ", "frame rates to run", "500,1000");
  cli.option("seconds", "S", "duration of each run", "10");
  cli.option("paths", "LIST", "loan, copy or loan,copy", "loan,copy");
  cli.flag("json", "print the results as JSON");
  cli.flag("reader", "internal: run as the reader process");
  cli.option("path", "loan|copy", "internal: the reader's path", "loan");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log("bench-frames", tweezers::common::LogLevel::kWarn);
  try {
    tr::configure_logger(cli, log);
    tr::NodeOptions options = tr::node_options(cli);
    if (cli.has("reader")) {
      options.name = "bench-reader";
      tr::Node node(options, log);
      return run_reader(node, cli.get("path") == "loan", shutdown);
    }
    const auto rates = cli.get_doubles("rates");
    const double seconds = cli.get_double("seconds");
    const std::string paths = cli.get("paths");
    std::vector<bool> loans;
    if (paths.find("loan") != std::string::npos) loans.push_back(true);
    if (paths.find("copy") != std::string::npos) loans.push_back(false);
    if (loans.empty()) throw tweezers::common::CliError("--paths must name loan and/or copy");
    std::vector<RunResult> results;
    for (double rate : rates) {
      for (bool loan : loans) {
        if (shutdown.requested()) break;
        std::fprintf(stderr, "running %s at %.0f Hz for %.0f s...\n", loan ? "loan" : "copy", rate,
                     seconds);
        results.push_back(run_writer("/proc/self/exe", options, loan, rate, seconds, log));
      }
    }
    tweezers::common::JsonWriter j;
    j.begin_object().key("results").begin_array();
    for (const auto& r : results) {
      j.begin_object().key("path").value(r.path).key("rate_hz").value(r.rate_hz);
      j.key("sent").value(r.sent).key("reader").raw(r.reader_json.empty() ? "null" : r.reader_json);
      j.end_object();
    }
    j.end_array().key("provenance");
    tweezers::common::write_provenance(
        j, tweezers::common::collect_provenance({tr::resolve_qos_file(cli.get_or("qos", ""))}));
    j.end_object();
    if (cli.has("json")) {
      std::puts(j.str().c_str());
    } else {
      std::printf("%-5s %8s %8s %8s %8s %10s %10s %10s\n", "path", "rate", "sent", "received",
                  "lost", "p50 [us]", "p99 [us]", "max [us]");
      for (const auto& r : results) {
        // A compact parse of the reader's own JSON line.
        auto field = [&](const char* key) {
          const std::string k = std::string("\"") + key + "\":";
          const auto pos = r.reader_json.find(k);
          return pos == std::string::npos ? -1.0
                                          : std::atof(r.reader_json.c_str() + pos + k.size());
        };
        const double received = field("received");
        std::printf("%-5s %8.0f %8llu %8.0f %8.0f %10.1f %10.1f %10.1f\n", r.path.c_str(),
                    r.rate_hz, static_cast<unsigned long long>(r.sent), received,
                    static_cast<double>(r.sent) - received, field("p50_us"), field("p99_us"),
                    field("max_us"));
      }
    }
    return 0;
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 1;
  }
}
