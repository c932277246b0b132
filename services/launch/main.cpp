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
#include "common/launch_compose.hpp"
#include "common/launch_spec.hpp"
#include "common/log.hpp"
#include "services/launch/shm_zombies.hpp"
#include "services/launch/summary.hpp"
#include "services/launch/supervisor.hpp"

namespace launch = tweezers::launch;
namespace common = tweezers::common;

namespace {

std::string own_bin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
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

void add_options(common::Cli& cli) {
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
}

// Before any child exists: the signals we wait for arrive only through the returned
// signalfd (-1 when it cannot be made). With --exit-with-parent, the parent's death is one.
int block_signals(bool exit_with_parent, pid_t& parent) {
  sigset_t signals;
  sigemptyset(&signals);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&signals, s);
  sigprocmask(SIG_BLOCK, &signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  if (exit_with_parent) {
    parent = getppid();
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) raise(SIGTERM);  // it died before the request took effect
  }
  return signalfd(-1, &signals, SFD_CLOEXEC | SFD_NONBLOCK);
}

// The launch file with the command line's overrides, composed (launch_compose.hpp).
// Missing config files are logged (and make missing true), checked before composition
// hides the nodes' entries. Throws on a bad file or option.
launch::LaunchSpec load_spec(const common::Cli& cli, common::Logger& log, bool& missing) {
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
  launch::LaunchSpec spec = launch::load_launch_file(cli.positionals()[0]);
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
    missing = true;
  }
  return launch::compose(spec);
}

// Each enabled process's executable, beside the launcher or on $PATH ("" for disabled
// ones); those not found are logged and make missing true.
std::vector<std::string> resolve_executables(const launch::LaunchSpec& spec,
                                             const common::Logger& log, bool& missing) {
  const std::string bin_dir = own_bin_dir();
  const char* path_env = std::getenv("PATH");
  std::vector<std::string> executables;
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
  return executables;
}

// The parent died (a SIGKILLed runner): its own Fast DDS segments and ports are left
// behind with nobody to remove them; our nodes have stopped and removed theirs.
void clean_after_parent(pid_t parent, int domain, const common::Logger& log) {
  const launch::ZombieClean z = launch::remove_fastdds_zombies("/dev/shm", domain);
  const int pools = launch::remove_datasharing_of(parent);
  log.info(
      "the parent (pid %d) died: removed %d segments, %d ports and %d data-sharing pools "
      "of dead processes from /dev/shm",
      static_cast<int>(parent), z.segments, z.ports, pools);
}

}  // namespace

int main(int argc, char** argv) {
  common::Cli cli("tweezers-launch",
                  "Starts the processes of a deployment (config/launch/*.yaml) with one domain "
                  "id and QoS profiles file, prefixes their output with their names, restarts "
                  "crashed ones per policy, and stops them all on SIGINT/SIGTERM.");
  add_options(cli);
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("launch");
  pid_t parent = -1;
  const int signal_fd = block_signals(cli.has("exit-with-parent"), parent);
  if (signal_fd < 0) {
    log.error("cannot create a signalfd");
    return 1;
  }
  launch::LaunchSpec spec;
  bool missing = false;
  try {
    spec = load_spec(cli, log, missing);
  } catch (const std::exception& e) {
    log.error("%s", e.what());
    return 2;
  }
  const std::vector<std::string> executables = resolve_executables(spec, log, missing);
  if (missing) return 1;
  if (cli.has("check")) {
    launch::print_commands(spec, executables, cli.has("json"));
    return 0;
  }
  std::optional<common::IdlePoller> idle_poller;
  if (cli.has("idle-poll")) idle_poller.emplace(log);
  launch::Supervisor supervisor(spec, executables, signal_fd, log);
  if (parent > 0) supervisor.set_parent(parent);
  const launch::LaunchResult result = supervisor.run();
  if (parent > 0 && parent_died(parent)) clean_after_parent(parent, spec.domain, log);
  launch::log_result(result, log);
  if (cli.has("json")) launch::print_result_json(result);
  return result.exit_code;
}
