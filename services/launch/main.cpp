// tweezers-launch: starts the processes a launch file lists (config/launch/*.yaml), with
// one domain id and QoS profiles file for all, prefixes their output with their names,
// restarts crashed ones per policy and stops them all on SIGINT/SIGTERM.
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "common/cli.hpp"
#include "common/idle_poll.hpp"
#include "common/json.hpp"
#include "common/launch_compose.hpp"
#include "common/launch_spec.hpp"
#include "common/log.hpp"
#include "services/launch/shm_zombies.hpp"
#include "services/launch/supervisor.hpp"

namespace launch = tweezers::launch;
namespace common = tweezers::common;

namespace {

std::string own_bin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

void print_commands(const launch::LaunchSpec& spec, const std::vector<std::string>& exes,
                    bool json) {
  common::JsonWriter j;
  j.begin_object().key("file").value(spec.file).key("domain").value(spec.domain);
  j.key("qos").value(spec.qos).key("processes").begin_array();
  for (std::size_t i = 0; i < spec.processes.size(); ++i) {
    const auto& p = spec.processes[i];
    if (!p.enabled) continue;
    const auto argv = launch::command_line(spec, p, exes[i]);
    j.begin_object().key("name").value(p.name).key("argv").array(argv);
    j.key("restart").value(p.restart == launch::RestartPolicy::kOnFailure ? "on-failure" : "never");
    j.key("required").value(p.required).key("rt_priority").value(p.rt_priority);
    j.key("cpus").begin_array();
    for (const int c : p.cpus) j.value(c);
    j.end_array().end_object();
    if (!json) {
      std::string cmd;
      for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
      std::string sched;
      if (p.rt_priority > 0) {
        sched += " [SCHED_FIFO ";
        sched += std::to_string(p.rt_priority);
        sched += ']';
      }
      if (!p.cpus.empty()) {
        sched += " [cpus";
        for (const int c : p.cpus) {
          sched += ' ';
          sched += std::to_string(c);
        }
        sched += ']';
      }
      std::printf("%s: %s%s\n", p.name.c_str(), cmd.c_str(), sched.c_str());
    }
  }
  j.end_array().end_object();
  if (json) std::puts(j.str().c_str());
}

// The parent has died: re-parented already, or its main thread is a zombie (a process
// being killed), in which case its other threads' exit is waited for (up to 2 s), so that
// its files, locks included, are closed before anything is judged a zombie.
bool parent_died(pid_t parent) {
  const auto dead = [parent] {
    std::ifstream stat("/proc/" + std::to_string(parent) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;
    const auto close = line.rfind(')');
    return close == std::string::npos || close + 2 >= line.size() || line[close + 2] == 'Z' ||
           line[close + 2] == 'X';
  };
  if (getppid() == parent && !dead()) return false;
  for (int i = 0; i < 200 && getppid() == parent; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return getppid() != parent;
}

}  // namespace

int main(int argc, char** argv) {
  common::Cli cli("tweezers-launch",
                  "Starts the processes of a deployment (config/launch/*.yaml) with one domain "
                  "id and QoS profiles file, prefixes their output with their names, restarts "
                  "crashed ones per policy, and stops them all on SIGINT/SIGTERM.");
  cli.positional("LAUNCH_FILE", "the launch file (YAML)");
  cli.option("domain", "ID", "DDS domain id for every process (overrides the file's)");
  cli.option("qos", "FILE", "Fast DDS XML profiles for every process (overrides the file's)");
  cli.option("camera-rate", "HZ",
             "camera rate every node derives its deadlines from, as $TWEEZERS_CAMERA_RATE_HZ; "
             "0 = no deadlines (overrides the file's camera_rate_hz)");
  cli.multi("set", "NAME.KEY=VALUE",
            "override a process's setting, e.g. servo.arg=--lockstep, tracker.enabled=false, "
            "sim.config=my.yaml (give the launch file before --set)");
  cli.flag("check", "validate the file, print the command lines and exit");
  cli.flag("exit-with-parent",
           "stop everything (as on SIGTERM) when the process that started the launcher dies, "
           "e.g. a trial runner that crashed");
  cli.flag("json", "with --check: the command lines as JSON; else a JSON summary at exit");
  cli.option("log-level", "LEVEL", "debug, info, warn, error or off (default: info)");
  cli.flag("idle-poll",
           "keep every CPU out of its halt state while the processes run (one SCHED_IDLE "
           "spinner per CPU in the launcher, pre-empted by any other work): for a virtual "
           "machine without a polling idle driver; costs the CPUs' idle time");
  cli.epilog(
      "exit status: 0 when stopped by a signal or a required process ended successfully; 1 "
      "when a process failed to start, a required one failed or one ended for good with a "
      "failure; 2 on a bad launch file or bad options.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("launch");

  // Before any child exists: the signals we wait for arrive only through the signalfd.
  sigset_t signals;
  sigemptyset(&signals);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&signals, s);
  sigprocmask(SIG_BLOCK, &signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  pid_t parent = -1;
  if (cli.has("exit-with-parent")) {
    parent = getppid();
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) raise(SIGTERM);  // it died before the request took effect
  }
  const int signal_fd = signalfd(-1, &signals, SFD_CLOEXEC | SFD_NONBLOCK);
  if (signal_fd < 0) {
    log.error("cannot create a signalfd");
    return 1;
  }

  launch::LaunchSpec spec;
  std::vector<std::string> executables;
  bool missing_config = false;
  try {
    if (cli.has("log-level")) {
      const auto level = common::parse_log_level(cli.get("log-level"));
      if (!level) throw common::CliError("--log-level '" + cli.get("log-level") + "' is unknown");
      log.set_level(*level);
    }
    if (cli.positionals().size() != 1) {
      std::string given;
      for (const auto& p : cli.positionals()) given += " '" + p + "'";
      throw common::CliError("expected exactly one launch file, got " +
                             std::to_string(cli.positionals().size()) + given + " (see --help)");
    }
    spec = launch::load_launch_file(cli.positionals()[0]);
    if (cli.has("domain")) launch::set_domain(spec, cli.get_int("domain"));
    if (cli.has("camera-rate")) launch::set_camera_rate(spec, cli.get_double("camera-rate"));
    if (cli.has("qos")) {
      spec.qos = cli.get("qos");
      if (!std::filesystem::is_regular_file(spec.qos)) {
        throw common::CliError("--qos: no such file '" + spec.qos + "'");
      }
    }
    for (const auto& s : cli.get_all("set")) launch::apply_override(spec, s);
    for (const auto& problem : launch::missing_files(spec)) {
      log.error("%s", problem.c_str());
      missing_config = true;
    }
    spec = launch::compose(spec);
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 2;
  }

  const std::string bin_dir = own_bin_dir();
  const char* path_env = std::getenv("PATH");
  bool missing = missing_config;
  for (const auto& p : spec.processes) {
    std::string exe;
    if (p.enabled) {
      exe = launch::resolve_executable(p.executable, bin_dir, path_env ? path_env : "");
      if (exe.empty()) {
        log.error("process '%s' (%s): executable '%s' not found in %s or $PATH (or not executable)",
                  p.name.c_str(), p.where.c_str(), p.executable.c_str(), bin_dir.c_str());
        missing = true;
      }
    }
    executables.push_back(exe);
  }
  if (missing) return 1;
  if (cli.has("check")) {
    print_commands(spec, executables, cli.has("json"));
    return 0;
  }

  std::optional<common::IdlePoller> idle_poller;
  if (cli.has("idle-poll")) idle_poller.emplace(log);
  launch::Supervisor supervisor(spec, executables, signal_fd, log);
  if (parent > 0) supervisor.set_parent(parent);
  const launch::LaunchResult result = supervisor.run();
  if (parent > 0 && parent_died(parent)) {
    // The parent died (a SIGKILLed runner): its own Fast DDS segments and ports are left
    // behind with nobody to remove them; our nodes have stopped and removed theirs.
    const launch::ZombieClean z = launch::remove_fastdds_zombies("/dev/shm", spec.domain);
    const int pools = launch::remove_datasharing_of(parent);
    log.info(
        "the parent (pid %d) died: removed %d segments, %d ports and %d data-sharing pools "
        "of dead processes from /dev/shm",
        static_cast<int>(parent), z.segments, z.ports, pools);
  }
  for (const auto& p : result.processes) {
    log.info("%s: %s (started %d, restarted %d)", p.name.c_str(), p.last_status.c_str(), p.starts,
             p.restarts);
  }
  if (result.exit_code != 0) {
    std::string failed;
    for (const auto& p : result.processes) {
      if (p.failed) failed += (failed.empty() ? "" : ", ") + p.name;
    }
    log.error("exit 1: %s%s", result.reason.c_str(),
              failed.empty() ? "" : ("; failed: " + failed).c_str());
  }
  if (cli.has("json")) {
    common::JsonWriter j;
    j.begin_object().key("exit_code").value(result.exit_code).key("reason").value(result.reason);
    j.key("processes").begin_array();
    for (const auto& p : result.processes) {
      j.begin_object().key("name").value(p.name).key("starts").value(p.starts);
      j.key("restarts").value(p.restarts).key("failed").value(p.failed);
      j.key("status").value(p.last_status).end_object();
    }
    j.end_array().end_object();
    std::puts(j.str().c_str());
  }
  return result.exit_code;
}
