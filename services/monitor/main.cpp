// tweezers-monitor: subscribes to every topic and reports, per topic, rate, deadline,
// misses, liveliness and losses; per stage and end to end the latency from the stamps;
// and every node's system/diagnostics. Outputs: a live table, JSON lines, an HTTP
// /metrics endpoint (Prometheus text) and a final JSON summary.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/log.hpp"
#include "common/provenance.hpp"
#include "common/run_main.hpp"
#include "runtime/deadlines.hpp"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"
#include "services/monitor/config.hpp"
#include "services/monitor/dashboard.hpp"
#include "services/monitor/liveliness_log.hpp"
#include "services/monitor/miss_log.hpp"
#include "services/monitor/prometheus.hpp"
#include "services/monitor/reader_misses.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/stall_witness.hpp"
#include "services/monitor/timer_floor.hpp"
#include "services/monitor/topics.hpp"

namespace monitor = tweezers::monitor;
namespace runtime = tweezers::runtime;
namespace common = tweezers::common;

namespace {

void add_options(common::Cli& cli) {
  runtime::add_node_options(cli, "monitor", "config/services/monitor.yaml");
  cli.option("json-out", "FILE",
             "append one JSON report per period to FILE (overrides outputs.json_out)");
  cli.option("http-port", "PORT",
             "serve the dashboard (GET /) and GET /metrics (Prometheus text) on this TCP port; "
             "0 = off (overrides outputs.metrics_port)");
  cli.option("metrics-port", "PORT", "the same as --http-port");
  cli.option("http-bind", "ADDR", "address of the HTTP server (default 127.0.0.1)");
  cli.option("metrics-bind", "ADDR", "the same as --http-bind");
  cli.option("duration", "S", "stop after S seconds (default: until SIGINT/SIGTERM)");
  cli.flag("live", "show the live table even when stdout is not a terminal");
  cli.flag("json", "print the final summary as JSON on stdout at exit");
}

// What the command line and the config file ask of this run.
struct Settings {
  monitor::MonitorConfig config;
  runtime::NodeOptions node_options;
  std::string provenance;
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM
  bool live = false;
  bool json = false;
};

Settings load_settings(const common::Cli& cli) {
  Settings s;
  monitor::MonitorConfig& config = s.config;
  config = monitor::MonitorConfig::load(cli.get("config"));
  // The deployment's camera rate (--camera-rate or $TWEEZERS_CAMERA_RATE_HZ, which the
  // launcher sets for every process) wins over the file's, so the monitor requests
  // exactly the deadlines the writers offer.
  s.node_options = runtime::node_options(cli);
  runtime::NodeOptions& node_options = s.node_options;
  const char* env_rate = std::getenv("TWEEZERS_CAMERA_RATE_HZ");
  if (cli.has("camera-rate") || (env_rate != nullptr && *env_rate != '\0')) {
    config.camera_rate_hz = node_options.deadlines.camera_rate_hz;
  }
  node_options.deadlines = {config.camera_rate_hz, config.state_rate_hz, config.deadline_factor};
  for (const auto& topic : monitor::monitored_topics()) {
    const auto d = runtime::deadline_for(topic, node_options.deadlines);
    config.set_deadline(topic, d ? static_cast<std::uint64_t>(d->count()) : 0);
  }
  if (cli.has("json-out")) config.json_out = cli.get("json-out");
  s.provenance = common::provenance_json(common::collect_provenance(
      {cli.get("config"), runtime::resolve_qos_file(node_options.qos_file)}));
  for (const char* name : {"metrics-port", "http-port"}) {  // the later wins
    if (!cli.has(name)) continue;
    const long long port = cli.get_int(name);
    if (port < 0 || port > 65535) {
      throw common::CliError(std::string("--") + name + " must be in [0, 65535]");
    }
    config.metrics_port = static_cast<int>(port);
  }
  for (const char* name : {"metrics-bind", "http-bind"}) {
    if (cli.has(name)) config.metrics_bind = cli.get(name);
  }
  if (cli.has("live")) config.live = monitor::LiveMode::kOn;
  if (cli.has("duration")) {
    s.duration_s = cli.get_double("duration");
    if (s.duration_s <= 0.0) throw common::CliError("--duration must be more than 0");
  }
  s.json = cli.has("json");
  s.live = config.live == monitor::LiveMode::kOn ||
           (config.live == monitor::LiveMode::kAuto && isatty(1) && !s.json);
  return s;
}

// Where each period's report goes: the dashboard, the JSON lines file, the live table.
struct Outputs {
  std::ofstream json_out;
  std::unique_ptr<monitor::Dashboard> dashboard;
  bool live = false;

  void publish(const monitor::Report& report) {
    if (dashboard) dashboard->publish(report, monitor::format_prometheus(report));
    if (json_out.is_open()) json_out << monitor::to_json(report) << '\n' << std::flush;
    if (live) {
      const std::string screen = "\x1b[H\x1b[2J" + monitor::format_table(report);
      std::fwrite(screen.data(), 1, screen.size(), stdout);
      std::fflush(stdout);
    }
  }
};

void open_outputs(const Settings& s, common::Logger& log, Outputs& out) {
  const monitor::MonitorConfig& config = s.config;
  out.live = s.live;
  if (!config.json_out.empty()) {
    out.json_out.open(config.json_out, std::ios::app);
    if (!out.json_out) {
      throw std::runtime_error("cannot open '" + config.json_out + "' for writing");
    }
  }
  if (config.metrics_port > 0) {
    out.dashboard = std::make_unique<monitor::Dashboard>(config.metrics_bind, config.metrics_port);
    log.info("dashboard at http://%s:%d/, metrics at /metrics", config.metrics_bind.c_str(),
             out.dashboard->port());
  }
}

void log_liveliness(common::Logger& log, monitor::LivelinessLog& liveliness,
                    const std::vector<monitor::TopicInput>& topics) {
  for (const auto& e : liveliness.update(topics)) {
    if (e.lost) {
      log.warn("%s", monitor::describe(e).c_str());
    } else {
      log.info("%s", monitor::describe(e).c_str());
    }
  }
}

int run(const Settings& s, common::Logger& log, runtime::ShutdownSignal& shutdown) {
  const monitor::MonitorConfig& config = s.config;
  Outputs out;
  open_outputs(s, log, out);

  // A miss late by no more than the timer floor is the OS's resolution, not the cell's
  // lateness: measured here, before the monitor's own threads run, as a node's loop
  // sleeps (300 wake-ups at 1 ms), at the stall witness's priority so that the pipeline
  // starting beside it is not what is measured.
  const monitor::StallWitness witness(
      {.priority = config.stall_witness_priority,
       .period = std::chrono::nanoseconds(static_cast<std::int64_t>(config.stall_period_ms * 1e6)),
       .threshold =
           std::chrono::nanoseconds(static_cast<std::int64_t>(config.stall_threshold_us * 1e3))});
  if (witness.running()) {
    log.info(
        "stall witness: %d CPUs at SCHED_FIFO %d every %.1f ms, a wake-up %.0f us late "
        "is a stall",
        witness.cpus(), config.stall_witness_priority, config.stall_period_ms,
        config.stall_threshold_us);
  } else if (config.stall_witness_priority > 0) {
    log.warn("stall witness not running: %s; no deadline miss is taken for the machine's",
             witness.error().c_str());
  }
  const monitor::TimerFloor floor = monitor::measure_timer_floor(
      std::chrono::milliseconds(1), 300, witness.running() ? config.stall_witness_priority : 0);
  log.info("timer floor (%s): wake-up lateness p50 %.0f us, p99 %.0f us, max %.0f us",
           floor.fifo_priority > 0 ? "SCHED_FIFO" : "normal priority",
           static_cast<double>(floor.p50_ns) / 1e3, static_cast<double>(floor.p99_ns) / 1e3,
           static_cast<double>(floor.max_ns) / 1e3);
  monitor::MissLog misses(monitor::monitored_topics(), floor.p99_ns, 64, &witness.logs());
  monitor::ReaderMissTable reader_misses;

  runtime::Node node(s.node_options, log);
  monitor::TopicWatchers watchers(node, config, misses,
                                  out.dashboard ? out.dashboard->taps() : monitor::Taps{});
  node.start_diagnostics();
  const std::uint64_t start_ns = common::monotonic_ns();
  monitor::ReportBuilder builder(config, start_ns);
  monitor::LivelinessLog liveliness;
  const double duration_s = s.duration_s;
  const auto period =
      std::chrono::nanoseconds(static_cast<std::int64_t>(config.report_period_s * 1e9));
  for (std::uint64_t seq = 1;; ++seq) {
    std::uint64_t wake = start_ns + seq * static_cast<std::uint64_t>(period.count());
    if (duration_s > 0.0) {
      wake = std::min(wake, start_ns + static_cast<std::uint64_t>(duration_s * 1e9));
    }
    const std::uint64_t now0 = common::monotonic_ns();
    bool stop = wake > now0 && shutdown.wait_for(std::chrono::nanoseconds(wake - now0));
    stop = stop || shutdown.requested();
    const std::uint64_t now = common::monotonic_ns();
    if (duration_s > 0.0 && static_cast<double>(now - start_ns) / 1e9 >= duration_s) stop = true;

    monitor::Report report;
    const auto topics = watchers.topics();
    log_liveliness(log, liveliness, topics);
    auto nodes = watchers.nodes();
    watchers.with_stages([&](monitor::StageLatencies& stages) {
      report = builder.build(now, topics, stages, std::move(nodes), stop);
      stages.clear_period();
    });
    report.misses = misses.summary();
    report.readers = reader_misses.update(report.misses, report.nodes);
    report.time_base = common::time_base_name(common::process_time_base());
    report.provenance_json = s.provenance;
    out.publish(report);
    if (stop) {
      if (s.json) std::puts(monitor::to_json(report).c_str());
      break;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::ShutdownSignal shutdown;
  common::Cli cli("tweezers-monitor",
                  "Watches every topic: rate, deadline misses, liveliness and lost samples per "
                  "topic, latency per stage and end to end from the message stamps, and every "
                  "node's diagnostics.");
  add_options(cli);
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("monitor");
  return common::run_main(log, [&]() -> int {
    runtime::configure_logger(cli, log);
    const Settings settings = load_settings(cli);
    return run(settings, log, shutdown);
  });
}
