#pragma once
// What a set of trials of one scenario says: success rate with a 95% confidence
// interval, time to grasp, failure causes, deadline misses, end-to-end latency.
// Plain data in, plain data out (no DDS).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/stats.hpp"
#include "services/trials/cycle_stats.hpp"

namespace tweezers::trials {

// The sim's outcomes (idl TrialOutcome) plus the runner's own "no_result" when a trial
// produced no decided outcome in time.
enum class Outcome { kGrasped, kFlipped, kMissed, kDropped, kTimeout, kLost, kNoResult };
inline constexpr std::array<const char*, 7> kOutcomeNames = {
    "grasped", "flipped", "missed", "dropped", "timeout", "lost", "no_result"};
inline const char* outcome_name(Outcome o) {
  return kOutcomeNames[static_cast<int>(o)];
}

struct TrialRecord {
  std::uint64_t trial_id = 0;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kNoResult;
  double time_to_grasp_s = -1.0;  // from first sight of the target; grasped trials only
  double wall_s = 0.0;            // how long the trial took to run
  std::uint64_t frames = 0;       // frames the sim published in the trial
  std::uint64_t started_ns = 0;   // CLOCK_MONOTONIC at its start
  bool restart_overlap = false;   // a pipeline process was down during it (restarts.hpp)
};

using common::Interval;

struct ScenarioSummary {
  std::string scenario;
  std::size_t trials = 0;
  std::size_t grasped = 0;
  double success_rate = 0.0;
  Interval success_ci;
  common::Summary time_to_grasp_ms;
  std::array<std::size_t, kOutcomeNames.size()> outcomes{};
  std::uint64_t deadline_misses = 0;
  std::uint64_t frames = 0;
  common::Summary e2e_latency_us;
  double trials_per_second = 0.0;
  CycleBreakdown lockstep_cycle;  // lockstep only (count 0 in real time)
  // Real time: the misses per reader ("node r:topic") and every frame the sim published
  // meanwhile (trial and idle frames), the denominator of a miss rate.
  std::map<std::string, std::uint64_t> misses_by_reader;
  std::uint64_t frames_published = 0;
};

ScenarioSummary summarize_trials(const std::string& scenario,
                                 const std::vector<TrialRecord>& records,
                                 std::uint64_t deadline_misses,
                                 const std::vector<double>& e2e_latency_us, double wall_s);

// The seed of trial `index` of scenario `scenario_index` from the run's base seed, so a
// run is reproducible and trials do not share seeds (splitmix64 mixing).
std::uint64_t trial_seed(std::uint64_t base, std::uint64_t scenario_index, std::uint64_t index);

}  // namespace tweezers::trials
