#pragma once
// The run's figures: the data they are drawn from (the first trial of each scenario frame
// by frame, <scenario>_trajectory.csv; the end-to-end latency samples, latency_us.csv),
// then the figures themselves by scripts/plot_trials.py (matplotlib: SVG, PDF and PNG).
// Where python3 or matplotlib is missing the run says so and draws plain PNG previews
// with OpenCV (plot.hpp) instead, so a run never ends without a picture.
#include <string>
#include <utility>
#include <vector>

#include "common/log.hpp"

namespace tweezers::trials {

// One trial's ground truth, a row per frame (plain data: the DDS shell fills it).
struct Trajectory {
  std::vector<double> t, target_u, target_v, tip_u, tip_v, target_x, target_z, tip_x, tip_z;
  std::vector<int> visible, on_table, outcome;  // outcome: the TrialOutcome number
};

// Writes <scenario>_trajectory.csv per shown trial and latency_us.csv (if any samples);
// returns the files written. Throws std::runtime_error naming a file it cannot write.
std::vector<std::string> write_figure_data(
    const std::string& dir, const std::vector<std::pair<std::string, Trajectory>>& shown,
    const std::vector<double>& latency_us);

// The plotting script: $TWEEZERS_PLOT_SCRIPT, else the source tree's (when built from
// one), else the installed share/tweezers/plot_trials.py beside bin/. "" if none exists.
std::string plot_script_path(const std::string& bin_dir);

// Runs the script on dir (report.json and the data must be there); returns the figures
// written. On failure (no python3, no matplotlib, script error) logs why and draws the
// OpenCV previews instead, returning those.
std::vector<std::string> write_figures(const std::string& dir, const std::string& script,
                                       const std::vector<std::pair<std::string, Trajectory>>& shown,
                                       const std::vector<double>& latency_us,
                                       const common::Logger& log);

}  // namespace tweezers::trials
