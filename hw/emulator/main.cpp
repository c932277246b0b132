// tweezers-hw-emulator: an actuator controller on a UDP port, speaking hw/PROTOCOL.md.
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "hw/emulator/emulator_config.hpp"
#include "hw/emulator/error_report.hpp"
#include "hw/emulator/server.hpp"

namespace {

using namespace tweezers;

std::string counters_json(const hw::emulator::Server& server) {
  const auto& c = server.counters();
  common::JsonWriter j;
  j.begin_object();
  j.key("port").value(server.socket().local_port());
  j.key("commands").value(c.commands);
  j.key("replies").value(c.replies);
  j.key("dropped").value(c.dropped);
  j.key("silenced").value(c.silenced);
  j.key("silent_motion").value(c.silent_motion);
  j.key("silent_motion_window_us").value(c.silent_motion_window_ns / 1000);
  j.key("wrong_model").value(c.wrong_model);
  j.key("oversize").value(c.oversize);
  j.key("queue_full").value(c.queue_full);
  j.key("rejected").begin_object();
  for (std::size_t i = 1; i < c.rejected.size(); ++i) {
    j.key(hw::protocol::to_string(static_cast<hw::protocol::DecodeError>(i))).value(c.rejected[i]);
  }
  j.end_object();
  j.end_object();
  return j.str();
}

}  // namespace

int main(int argc, char** argv) {
  // Signals arrive on a file descriptor the server polls, so no handler or global flag.
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int stop_fd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);

  common::Cli cli("tweezers-hw-emulator",
                  "Emulated actuator controller: answers hw/PROTOCOL.md commands on a UDP port "
                  "with the state of joints integrated within the URDF limits.");
  cli.option("config", "FILE", "emulator configuration", "config/services/hw_emulator.yaml");
  cli.option("bind", "ADDR", "override: local IPv4 address");
  cli.option("port", "N", "override: UDP port (0 picks a free one, printed with --json)");
  cli.option("drop", "FRACTION", "override: fraction of replies dropped, 0..1");
  cli.option("delay-us", "US", "override: delay every reply by this many microseconds");
  cli.option("silent-after", "N", "override: stop replying after N replies (0 = never)");
  cli.option("seed", "N", "override: seed of the reply-drop draw");
  cli.option("log-level", "LEVEL", "debug, info, warn, error, off", "info");
  cli.flag("json", "print {\"listening\":PORT} when ready and the counters as JSON on exit");
  cli.epilog("Stops on SIGINT/SIGTERM. Exit codes: 0 stopped, 1 bad configuration, 2 bad usage.");
  if (auto rc = cli.parse(argc, argv)) return *rc;

  common::Logger log("hw-emulator");
  return common::run_main(log, [&]() -> int {
    const auto level = common::parse_log_level(cli.get("log-level"));
    if (!level) throw common::CliError("--log-level: unknown level '" + cli.get("log-level") + "'");
    log.set_level(*level);
    if (stop_fd < 0) throw std::runtime_error("signalfd failed");
    auto config = hw::emulator::EmulatorConfig::load(cli.get("config"));
    if (cli.has("bind")) config.bind = cli.get("bind");
    if (cli.has("port")) {
      const long long port = cli.get_int("port");
      if (port < 0 || port > 65535) throw common::CliError("--port: must be 0..65535");
      config.port = static_cast<std::uint16_t>(port);
    }
    if (cli.has("drop")) config.faults.drop_fraction = cli.get_double("drop");
    if (cli.has("delay-us")) {
      const double us = cli.get_double("delay-us");
      if (us < 0.0 || us > 1e6) throw common::CliError("--delay-us: must be 0..1e6");
      config.faults.delay_ns = static_cast<std::uint64_t>(us * 1e3);
    }
    if (cli.has("silent-after")) {
      const long long n = cli.get_int("silent-after");
      if (n < 0) throw common::CliError("--silent-after: must be >= 0");
      config.faults.silent_after = static_cast<std::uint64_t>(n);
    }
    if (cli.has("seed")) config.faults.seed = static_cast<std::uint64_t>(cli.get_int("seed"));

    hw::emulator::Server server(hw::emulator::make_plant(config),
                                hw::link::UdpSocket::bind(config.bind, config.port), config.faults);
    log.info("listening on %s:%u", config.bind.c_str(), server.socket().local_port());
    if (cli.has("json")) {
      std::printf("{\"listening\":%u}\n", server.socket().local_port());
      std::fflush(stdout);
    }
    // Bad datagrams are logged as they come, at most one line a second (a flood is one
    // line a second); the full counters still go out with --json at exit.
    hw::emulator::ErrorReport errors(1'000'000'000);
    while (!server.stopped()) {
      server.serve_once(stop_fd, 1'000'000);
      if (const auto line = errors.update(server.counters(), common::monotonic_ns())) {
        log.warn("%s", line->c_str());
      }
    }
    if (cli.has("json")) std::printf("%s\n", counters_json(server).c_str());
    log.info("stopped after %llu commands, %llu replies",
             static_cast<unsigned long long>(server.counters().commands),
             static_cast<unsigned long long>(server.counters().replies));
    return 0;
  });
}
