#pragma once
// The trial report: a terminal table and the JSON document (plain data in).
#include <string>
#include <vector>

#include "common/provenance.hpp"
#include "services/trials/outcome_stats.hpp"
#include "services/trials/restarts.hpp"

namespace tweezers::trials {

struct RunInfo {
  std::uint64_t base_seed = 0;
  bool realtime = false;
  int domain = 0;
  std::string launch_file;
  double wall_s = 0.0;
  // Lateness of a plain 1 kHz sleep loop run beside the trials (real time only): the
  // machine's own timer floor, against which deadline misses are to be read.
  bool timer_floor_measured = false;
  common::Summary timer_floor_us;
  // The loop's scheduling: SCHED_FIFO at this priority (the sim's, so the floor is what
  // the pipeline's threads can expect), or 0 for normal scheduling (asked or refused).
  int timer_floor_priority = 0;
  // --idle-poll: the CPUs were kept out of halt by SCHED_IDLE spinners (common/idle_poll.hpp).
  bool idle_poll = false;
  // What produced the run (build, machine, command line, configs' hashes).
  common::Provenance provenance;
};

std::string format_table(const std::vector<ScenarioSummary>& summaries);
std::string format_timer_floor(const RunInfo& info);
std::string format_json(const RunInfo& info, const std::vector<ScenarioSummary>& summaries,
                        const std::vector<std::pair<std::string, std::vector<TrialRecord>>>& trials,
                        const std::vector<std::string>& plots,
                        const RestartReport* restarts = nullptr, double restarts_t0_s = 0.0);

}  // namespace tweezers::trials
