#pragma once
// The trial report: a terminal table and the JSON document (plain data in).
#include <string>
#include <vector>

#include "services/trials/outcome_stats.hpp"

namespace tweezers::trials {

struct RunInfo {
  std::uint64_t base_seed = 0;
  bool realtime = false;
  int domain = 0;
  std::string launch_file;
  double wall_s = 0.0;
};

std::string format_table(const std::vector<ScenarioSummary>& summaries);
std::string format_json(const RunInfo& info, const std::vector<ScenarioSummary>& summaries,
                        const std::vector<std::pair<std::string, std::vector<TrialRecord>>>& trials,
                        const std::vector<std::string>& plots);

}  // namespace tweezers::trials
