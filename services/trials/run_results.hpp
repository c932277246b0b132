#pragma once
// What a run of trials gathered, scenario by scenario: the report's input (plain data).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "services/trials/figures.hpp"
#include "services/trials/outcome_stats.hpp"

namespace tweezers::trials {

struct RunResults {
  std::vector<ScenarioSummary> summaries;
  std::vector<std::pair<std::string, std::vector<TrialRecord>>> records;  // per scenario
  std::vector<std::pair<std::string, Trajectory>> shown;  // each scenario's first trial
  std::vector<double> latency_us;                         // every scenario's, real time
  std::size_t done = 0;
  std::size_t grasped = 0;
  bool all_decided = true;  // every trial produced an outcome
  std::uint64_t t0_ns = 0;  // CLOCK_MONOTONIC at the run's start
};

// Whether trial `index` of a scenario is to run: the next of --trials, or, with
// --duration, while the scenario's share of it (elapsed_s so far) lasts.
bool wants_trial(int trials, double duration_s, std::size_t scenarios, int index, double elapsed_s);

}  // namespace tweezers::trials
