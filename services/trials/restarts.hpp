#pragma once
// Process restarts in the pipeline, read from the launcher's lines in pipeline.log
// ("started NAME (pid N) at t=T s", "NAME STATUS after U s at t=T s; restart k of m",
// "... (no restarts left)"; t is CLOCK_MONOTONIC, the runner's clock too), and which
// trials overlapped an outage: from a process's death to its next start. Plain data,
// no DDS.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "services/trials/outcome_stats.hpp"

namespace tweezers::trials {

struct Outage {
  double down_s = 0.0;         // monotonic seconds: the process ended
  double up_s = -1.0;          // its next start; -1: not started again
  std::string status;          // "killed by signal 9 (Killed)"
  double restart_in_s = -1.0;  // the launcher's backoff before the restart; -1: none due
};

struct ProcessRestarts {
  std::string name;
  int starts = 0;
  int restarts = 0;  // starts after the first
  std::vector<Outage> outages;
};

struct RestartReport {
  std::vector<ProcessRestarts> processes;  // in order of first start
  std::size_t trials_overlapped = 0;
  int total_restarts() const;
};

RestartReport parse_launch_log(std::istream& in);
// An unreadable file reads as no restarts (the launcher may not have written yet).
RestartReport read_launch_log(const std::string& path);
// The longest backoff of a restart the launcher has scheduled and not yet made (the
// process is down, "; restart k of m in D s"); -1 when none is pending.
double pending_restart_s(const RestartReport& r);

// Whether [start_s, end_s] (monotonic seconds) meets an outage of any process.
bool overlaps_outage(const RestartReport& r, double start_s, double end_s);
// Sets TrialRecord::restart_overlap on every trial that met an outage; counts them.
void mark_restart_overlaps(RestartReport& r,
                           std::vector<std::pair<std::string, std::vector<TrialRecord>>>& trials);

// The "restarts" object of report.json; times are seconds from t0_s (the run's start).
void restarts_json(common::JsonWriter& j, const RestartReport& r, double t0_s);
// The table's lines: per process that restarted, its count and outages; "" when none did.
std::string format_restarts(const RestartReport& r, double t0_s);

}  // namespace tweezers::trials
