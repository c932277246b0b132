#pragma once
// tweezers-trials' command line: what a run is asked to do, checked once, and the
// tweezers-launch command line that starts its pipeline. No DDS, no side effects.
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::common {
class Cli;
}

namespace tweezers::trials {

// The scenarios a run can ask for ("all" is every one, in this order).
inline const std::vector<std::string> kScenarios = {"plane_slide", "upward", "downward"};

struct Options {
  std::vector<std::string> scenarios;
  int trials = 10;
  std::uint64_t seed = 1;
  bool realtime = false;
  bool json = false;
  bool attach = false;
  bool trace = false;
  std::string launch_file;
  std::string out_dir;
  double trial_timeout_s = 30.0;
  double ready_timeout_s = 60.0;
  int start_attempts = 3;            // launched pipeline starts before giving up (--start-attempts)
  double duration_s = 0.0;           // > 0: wall time per scenario instead of a trial count
  double camera_rate_hz = 0.0;       // > 0: real time at this rate instead of the launch file's
  int floor_priority = 0;            // SCHED_FIFO of the timer-floor loop; 0 = normal
  bool idle_poll = false;            // keep the CPUs out of halt (common/idle_poll.hpp)
  std::vector<std::uint64_t> seeds;  // --seeds: these trials instead of --trials derived ones
  int domain = 0;
  std::string qos;  // as given ("" = the default profiles; the caller resolves it)
};

// Declares tweezers-trials' options on cli; declare_video, when given, declares the
// video options at their place in --help (they belong to the DDS shell, video_tap.hpp).
void declare_options(common::Cli& cli, void (*declare_video)(common::Cli&) = nullptr);

// The options after cli.parse(); throws common::CliError naming the option that is bad
// or that excludes another. The floor's priority defaults to the launch file's highest
// rt_priority in real time (common::ConfigError when that file is bad).
Options read_options(const common::Cli& cli);

// "plane_slide", "upward", "downward" or "all"; throws common::CliError otherwise.
std::vector<std::string> parse_scenarios(const std::string& name);

// The seed of trial `index` of scenario `scenario_index`: --seeds' entry, else derived
// from --seed (outcome_stats.hpp's trial_seed).
std::uint64_t seed_of(const Options& o, std::size_t scenario_index, std::size_t index);

// The tweezers-launch command line of the run's pipeline: lockstep at camera rate 0 (it
// runs as fast as its slowest process), real time at --camera-rate when given.
// qos is the resolved profiles file.
std::vector<std::string> launch_command(const Options& o, const std::string& bin_dir,
                                        const std::string& qos);

}  // namespace tweezers::trials
