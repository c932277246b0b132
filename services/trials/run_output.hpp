#pragma once
// What a finished run leaves: the launcher's restarts once they have settled,
// report.json (written before the figures, whose script reads it, and again with their
// list), the figures, and on stdout the table or the JSON report. Plain data in.
#include <functional>
#include <string>
#include <vector>

#include "common/log.hpp"
#include "services/trials/report.hpp"
#include "services/trials/restarts.hpp"
#include "services/trials/run_results.hpp"

namespace tweezers::trials {

// The launcher's restarts from its log at log_path. A process that died near the end may
// still be in the launcher's backoff: the restart it announced is waited for (its delay
// and 2 s, at most 10 s, or until stop() says so), so that the report says when it came
// back instead of "not back" for a restart made a moment later.
RestartReport settled_restarts(const std::string& log_path, const std::function<bool()>& stop);

struct WrittenReport {
  std::string json;                // report.json's text
  std::vector<std::string> plots;  // the figures written
};

// report.json, the figures' data and the figures into out_dir (plot_script draws them,
// plot.hpp's fallback when it cannot). Throws std::runtime_error naming a file it cannot
// write.
WrittenReport write_report(const std::string& out_dir, const RunInfo& info, const RunResults& r,
                           const RestartReport* restarts, const std::string& plot_script,
                           common::Logger& log);

// The line under the table: mode, seed, where the report is and the figures.
std::string format_run_footer(const RunInfo& info, const std::string& out_dir,
                              const std::vector<std::string>& plots);

// The table with the timer floor, the restarts and the footer under it: what a run that
// was not asked for --json prints.
std::string format_run_text(const RunInfo& info, const RunResults& r, const RestartReport* restarts,
                            const std::string& out_dir, const std::vector<std::string>& plots);

}  // namespace tweezers::trials
