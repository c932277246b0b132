#include "services/trials/options.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

#include "common/cli.hpp"
#include "services/trials/floor_priority.hpp"
#include "services/trials/outcome_stats.hpp"
#include "services/trials/seed_list.hpp"

namespace tweezers::trials {

namespace fs = std::filesystem;
using common::CliError;

namespace {

void declare_run_options(common::Cli& cli) {
  cli.option("scenario", "NAME", "plane_slide, upward, downward or all", "all");
  cli.option("trials", "N", "trials per scenario", "10");
  cli.option("duration", "S",
             "instead of --trials: run trials for S seconds of wall time in all, shared "
             "equally by the scenarios (for the real-time figures)");
  cli.option("camera-rate", "HZ",
             "real time: run the pipeline at this camera rate (deadlines, sim frames, servo "
             "period) instead of the launch file's");
  cli.option("seed", "S", "base seed; trial seeds derive from it", "1");
  cli.option("seeds", "LIST",
             "instead of --trials: run exactly these trial seeds (comma-separated), in order, "
             "per scenario");
  cli.flag("realtime", "run the sim at wall-clock rate (default: lockstep, deterministic)");
  cli.flag("json", "print the JSON report on stdout instead of the table");
  cli.option("launch", "FILE", "launch file of the pipeline", "config/launch/sim.yaml");
  cli.option("out", "DIR", "where the JSON report, plots and pipeline log go", "out/trials");
  cli.option("trial-timeout", "S", "wall-clock limit of one trial", "30");
  cli.option("ready-timeout", "S", "wall-clock limit for the pipeline to come up", "60");
  cli.option("start-attempts", "N",
             "start a launched pipeline that is not up within --ready-timeout again, up to N "
             "starts in all (a secured handshake of Fast DDS 2.9.1 can hang for good)",
             "3");
  cli.flag("attach", "use an already running pipeline instead of launching one");
  cli.flag("trace",
           "write a CSV per trial (ground truth, features, servo status per frame) to --out");
}

void declare_machine_options(common::Cli& cli) {
  cli.flag("idle-poll",
           "keep every CPU out of its halt state while the trials run (one SCHED_IDLE "
           "spinner per CPU, pre-empted by any other work): on a virtual machine a halted "
           "vCPU's wake-up is the largest part of a hop's tail; costs the CPUs' idle time");
  cli.option("domain", "ID", "DDS domain id of the pipeline", "0");
  cli.option("qos", "FILE", "Fast DDS XML profiles (default: the project's)");
  cli.environment("FASTRTPS_DEFAULT_PROFILES_FILE",
                  "Fast DDS XML profiles when --qos is not given");
  cli.option("log-level", "LEVEL", "debug, info, warn, error or off", "warn");
  cli.option("floor-priority", "P",
             "real time: SCHED_FIFO priority of the timer-floor loop; 0 = normal scheduling "
             "(default: the highest rt_priority in --launch, the sim's 90 in "
             "config/launch/sim.yaml, so the floor is what the pipeline's threads get)");
  cli.option("security", "DIR",
             "DDS Security for the runner and every process it launches, each under its node "
             "name's identity (sets $TWEEZERS_SECURITY_DIR; config/security/README.md)");
  cli.epilog(
      "Exit status: 0 when every trial produced an outcome, 1 otherwise or on error, 2 on bad "
      "options.");
}

// --trials, --seed, --seeds and --duration: how many trials, and which.
void read_trial_counts(const common::Cli& cli, Options& o) {
  o.trials = static_cast<int>(cli.get_int("trials"));
  if (o.trials < 1 || o.trials > 100000) throw CliError("--trials must be 1..100000");
  o.seed = static_cast<std::uint64_t>(cli.get_int("seed"));
  if (cli.has("seeds")) {
    if (cli.has("duration")) throw CliError("--seeds and --duration exclude");
    o.seeds = parse_seed_list(cli.get("seeds"));
    o.trials = static_cast<int>(o.seeds.size());
  }
  if (cli.has("duration")) {
    o.duration_s = cli.get_double("duration");
    if (!(o.duration_s > 0.0 && o.duration_s <= 86400.0))
      throw CliError("--duration must be in (0, 86400] seconds");
  }
}

// --camera-rate and --floor-priority: what only real time uses.
void read_realtime(const common::Cli& cli, Options& o) {
  if (cli.has("camera-rate")) {
    o.camera_rate_hz = cli.get_double("camera-rate");
    if (!o.realtime)
      throw CliError("--camera-rate needs --realtime (lockstep runs at the scenarios' own rate)");
    if (!(o.camera_rate_hz >= 1.0 && o.camera_rate_hz <= 10000.0))
      throw CliError("--camera-rate must be 1..10000 Hz");
  }
  if (cli.has("floor-priority")) {
    o.floor_priority = static_cast<int>(cli.get_int("floor-priority"));
    if (o.floor_priority < 0 || o.floor_priority > 99)
      throw CliError("--floor-priority must be 0..99");
  } else if (std::error_code ec;
             o.realtime && (!o.attach || fs::is_regular_file(o.launch_file, ec))) {
    // (Attached to a pipeline whose launch file is not here, the floor runs on normal
    // scheduling, which its line says.)
    o.floor_priority = top_rt_priority(o.launch_file);
  }
}

}  // namespace

void declare_options(common::Cli& cli, void (*declare_video)(common::Cli&)) {
  declare_run_options(cli);
  if (declare_video) declare_video(cli);
  declare_machine_options(cli);
}

std::vector<std::string> parse_scenarios(const std::string& name) {
  if (name == "all") return kScenarios;
  if (std::find(kScenarios.begin(), kScenarios.end(), name) != kScenarios.end()) return {name};
  throw CliError("--scenario '" + name + "' is not one of plane_slide, upward, downward, all");
}

Options read_options(const common::Cli& cli) {
  Options o;
  o.scenarios = parse_scenarios(cli.get("scenario"));
  read_trial_counts(cli, o);
  o.realtime = cli.has("realtime");
  o.json = cli.has("json");
  o.attach = cli.has("attach");
  o.trace = cli.has("trace");
  o.launch_file = cli.get("launch");
  o.out_dir = cli.get("out");
  o.idle_poll = cli.has("idle-poll");
  read_realtime(cli, o);
  o.trial_timeout_s = cli.get_double("trial-timeout");
  o.ready_timeout_s = cli.get_double("ready-timeout");
  if (!(o.trial_timeout_s > 0.0) || !(o.ready_timeout_s > 0.0)) {
    throw CliError("--trial-timeout and --ready-timeout must be positive seconds");
  }
  const std::int64_t attempts = cli.get_int("start-attempts");
  if (attempts < 1 || attempts > 10) throw CliError("--start-attempts must be 1..10");
  o.start_attempts = static_cast<int>(attempts);
  o.domain = static_cast<int>(cli.get_int("domain"));
  o.qos = cli.get_or("qos", "");
  return o;
}

std::uint64_t seed_of(const Options& o, std::size_t scenario_index, std::size_t index) {
  return o.seeds.empty() ? trial_seed(o.seed, scenario_index, index) : o.seeds.at(index);
}

std::vector<std::string> launch_command(const Options& o, const std::string& bin_dir,
                                        const std::string& qos) {
  // --exit-with-parent: a runner that dies (even by SIGKILL) takes the pipeline along.
  std::vector<std::string> args = {bin_dir + "/tweezers-launch",
                                   o.launch_file,
                                   "--exit-with-parent",
                                   "--domain",
                                   std::to_string(o.domain),
                                   "--qos",
                                   qos};
  if (o.realtime) {
    args.push_back("--set");
    args.push_back("sim.arg=--realtime");
    if (o.camera_rate_hz > 0.0) {
      args.push_back("--camera-rate");
      args.push_back(std::to_string(o.camera_rate_hz));
    }
  } else {
    // Lockstep runs at whatever pace the slowest process allows: wall-clock deadlines
    // mean nothing there; the sim counts commands that miss its lockstep timeout.
    args.push_back("--camera-rate");
    args.push_back("0");
  }
  return args;
}

}  // namespace tweezers::trials
