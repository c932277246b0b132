#pragma once
// What a launch file says: which processes make up a deployment, how each is started
// and restarted, and the domain id and QoS profiles every process shares. Parsed once
// and validated (file, line and key in every error); command-line overrides apply to
// the parsed spec with the same checks.
#include <string>
#include <utility>
#include <vector>

#include "common/config.hpp"

namespace tweezers::launch {

enum class RestartPolicy { kNever, kOnFailure };

struct ProcessSpec {
  std::string name;
  std::string executable;         // a name looked up in the launcher's bin/ then $PATH, or a path
  std::vector<std::string> args;  // passed after the options the launcher adds
  std::string config;             // passed as --config (resolved against the launch file)
  bool dds = true;                // a DDS node: gets --domain and --qos
  RestartPolicy restart = RestartPolicy::kNever;
  int max_restarts = 3;
  double restart_backoff_s = 0.5;  // first delay; doubles on each further restart
  double start_delay_s = 0.0;      // wait before starting it (after the previous one)
  std::string ready_pattern;       // if set, the next process waits for a line containing it
  double ready_timeout_s = 10.0;
  bool required = false;  // when it ends for good, everything stops
  bool enabled = true;
  // Real-time scheduling of the process, set between fork and exec so every thread it
  // starts (Fast DDS's receive threads included) inherits it. 0 = normal scheduling.
  int rt_priority = 0;    // SCHED_FIFO priority 1..99
  std::vector<int> cpus;  // CPU affinity; empty = any CPU
  std::vector<std::pair<std::string, std::string>> env;
  std::string where;         // "FILE:LINE" of its entry, for messages
  std::string config_where;  // where its config was set
};

// Nodes of the file run in one process (common/launch_compose.hpp). `process` is that
// process: its name, executable (the container) and start/restart settings; its args are
// made from the nodes' own entries by compose().
struct ComposedSpec {
  ProcessSpec process;
  std::vector<std::string> nodes;  // names of processes in the file
};

struct LaunchSpec {
  std::string file;
  int domain = 0;
  std::string qos;               // XML profiles file, "" = leave the environment's
  double camera_rate_hz = -1.0;  // deadlines' rate for every node; < 0 = leave the environment's
  double grace_period_s = 3.0;   // SIGTERM to SIGKILL
  double startup_s = 1.0;        // a process failing sooner than this failed to start
  double max_backoff_s = 10.0;
  std::vector<ProcessSpec> processes;
  std::vector<ComposedSpec> composed;  // empty: every process on its own
};

// Throws common::ConfigError ("FILE:LINE: key 'processes[1].restart': ...").
LaunchSpec load_launch_file(const std::string& path);
// Reads the keys the launcher supervises a process by (restart, max_restarts,
// restart_backoff_s, start_delay_s, ready_pattern, ready_timeout_s, required, enabled)
// into p, for a process entry and a composed group alike; throws at the offending key.
void read_supervision(const common::ConfigMap& m, ProcessSpec& p);
LaunchSpec parse_launch(const common::ConfigMap& root);

// Applies "NAME.KEY=VALUE" (KEY: executable, config, args, arg (appends one), restart,
// max_restarts, restart_backoff_s, start_delay_s, ready_pattern, ready_timeout_s,
// required, enabled, dds, rt_priority, cpus (comma-separated), env.VAR). Throws
// std::invalid_argument naming what is wrong.
void apply_override(LaunchSpec& spec, const std::string& assignment);
// Checks a domain id (0..232) and sets it; throws std::invalid_argument.
void set_domain(LaunchSpec& spec, long long domain);
// Checks a camera rate (0 = no deadlines, up to 100 kHz) and sets it.
void set_camera_rate(LaunchSpec& spec, double hz);

// Config files of enabled processes that do not exist, each "WHERE: process 'x': ...".
// Checked after overrides, so --set NAME.config=... or NAME.enabled=false can fix them.
std::vector<std::string> missing_files(const LaunchSpec& spec);

// Delay before restart number `restarts_done + 1`: backoff doubling, capped.
double restart_delay_s(const ProcessSpec& p, int restarts_done, double max_backoff_s);

// Resolves an executable: a name containing '/' is taken as is; otherwise it is looked
// up in bin_dir, then in each folder of path_env. Returns "" when nothing executable is found.
std::string resolve_executable(const std::string& executable, const std::string& bin_dir,
                               const std::string& path_env);

// The argv the launcher runs: resolved executable, then --config, --domain, --qos (for
// DDS nodes), then the process's own args.
std::vector<std::string> command_line(const LaunchSpec& spec, const ProcessSpec& p,
                                      const std::string& resolved_executable);

// The environment additions of every child: TWEEZERS_DOMAIN, FASTRTPS_DEFAULT_PROFILES_FILE
// (when a QoS file is set), TWEEZERS_CAMERA_RATE_HZ (when a rate is set: every node then
// derives the same deadlines, which DDS needs to match them), TWEEZERS_NODE_NAME, then
// the process's own env.
std::vector<std::pair<std::string, std::string>> child_environment(const LaunchSpec& spec,
                                                                   const ProcessSpec& p);

}  // namespace tweezers::launch
