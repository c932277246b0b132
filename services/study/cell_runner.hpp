#pragma once
// Runs one (variant, scenario) cell on the real pipeline: `tweezers-trials` with the
// variant's launch file, in lockstep, on the given seeds, with --trace; then reads its
// report.json and turns each trial's trace into metrics (trace_metrics.hpp).
#include <string>
#include <vector>

#include "services/study/study_report.hpp"

namespace tweezers::study {

struct CellRun {
  std::string trials_bin;   // path of tweezers-trials
  std::string launch_file;  // the variant's copy of config/launch/sim.yaml
  std::string scenario;
  std::vector<std::size_t> indexes;
  std::vector<std::uint64_t> seeds;  // one per index
  std::string out_dir;               // tweezers-trials' --out for this cell
  int domain = 0;
  double trial_timeout_s = 30.0;
  bool keep_traces = false;
};

// The world's parameters the metrics need, from the variant's tree (the sim's world
// flip speed, the scenario's grain radius).
TraceParams trace_params(const std::string& launch_file, const std::string& scenario);

// Throws std::runtime_error with the end of the cell's log when tweezers-trials failed
// without a report, or when the report's seeds are not the ones asked for.
std::vector<TrialResult> run_cell(const CellRun& run);

// The records of a tweezers-trials report.json paired with the seeds asked for, metrics
// from the traces beside it (for tests: a report and traces already on disk).
std::vector<TrialResult> read_cell(const CellRun& run, const std::string& report_path);

}  // namespace tweezers::study
