#include "services/trials/outcome_stats.hpp"

#include <cmath>

namespace tweezers::trials {

ScenarioSummary summarize_trials(const std::string& scenario,
                                 const std::vector<TrialRecord>& records,
                                 std::uint64_t deadline_misses,
                                 const std::vector<double>& e2e_latency_us, double wall_s) {
  ScenarioSummary s;
  s.scenario = scenario;
  s.trials = records.size();
  std::vector<double> ttg_ms;
  for (const auto& r : records) {
    s.frames += r.frames;
    s.outcomes[static_cast<std::size_t>(r.outcome)]++;
    if (r.outcome == Outcome::kGrasped) {
      ++s.grasped;
      if (r.time_to_grasp_s >= 0.0) ttg_ms.push_back(r.time_to_grasp_s * 1e3);
    }
  }
  s.success_rate = s.trials ? static_cast<double>(s.grasped) / static_cast<double>(s.trials) : 0.0;
  s.success_ci = common::wilson_interval(s.grasped, s.trials);
  s.time_to_grasp_ms = common::summarize(ttg_ms);
  s.deadline_misses = deadline_misses;
  s.e2e_latency_us = common::summarize(e2e_latency_us);
  s.trials_per_second = wall_s > 0.0 ? static_cast<double>(s.trials) / wall_s : 0.0;
  return s;
}

std::uint64_t trial_seed(std::uint64_t base, std::uint64_t scenario_index, std::uint64_t index) {
  std::uint64_t x =
      base ^ (scenario_index * 0x9E3779B97F4A7C15ULL) ^ (index * 0xD1B54A32D192ED03ULL);
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace tweezers::trials
