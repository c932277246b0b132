#pragma once
// A study's report: every trial of every (variant, scenario) cell, and what they say.
// The summaries (success with its Wilson interval, the paired difference against the
// baseline, the metrics' medians) are always computed from the trial records, so a
// report merged from shards is exactly the report of one unsharded run: same records,
// same JSON (no wall-clock figures in it; those go to the run's own log).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "services/study/seeds.hpp"
#include "services/study/study_file.hpp"
#include "services/study/trace_metrics.hpp"

namespace tweezers::study {

struct TrialResult {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::string outcome;             // tweezers-trials' outcome name ("grasped", "flipped", ...)
  double time_to_grasp_ms = kNaN;  // grasped trials only
  TrialMetrics metrics;
};

struct Cell {
  std::string variant;
  std::string scenario;
  std::vector<TrialResult> trials;  // by index
};

struct StudyReport {
  std::string study;
  std::uint64_t seed = 0;
  std::size_t trials = 0;  // per cell, over all shards
  std::string baseline;
  Shard shard;  // {0, 1}: complete
  std::vector<std::string> scenarios;
  nlohmann::json variants = nlohmann::json::array();  // name, claim, axis, x, set
  nlohmann::json sweeps = nlohmann::json::array();
  std::vector<Cell> cells;  // variant-major, in the study's order
};

// The header of a report for `study` before any trial ran.
StudyReport empty_report(const Study& study, std::size_t trials, std::uint64_t seed, Shard shard);

nlohmann::json to_json(const StudyReport& r);
// Throws std::runtime_error naming `file` and what is missing.
StudyReport from_json(const nlohmann::json& j, const std::string& file);

// Shards of one study (same study, seed, trial count, variants, shard count; each shard
// once) into the complete report. Throws std::runtime_error on any mismatch or gap.
StudyReport merge_reports(const std::vector<StudyReport>& shards);

// The terminal table: one row per cell.
std::string format_table(const StudyReport& r);

// Everything a cell's row says, also used by the JSON.
struct MetricSummary {
  std::size_t count = 0;
  double median = kNaN;
  double mean = kNaN;
};
struct CellSummary {
  std::size_t n = 0, grasped = 0;
  double rate = 0.0;
  double ci_low = 0.0, ci_high = 1.0;
  std::vector<std::pair<std::string, std::size_t>> outcomes;  // failures, by name
  bool paired = false;  // against the baseline's cell on the same seeds
  double diff = 0.0, diff_low = 0.0, diff_high = 0.0, mcnemar_p = 1.0;
  std::vector<std::pair<std::string, MetricSummary>> metrics;  // by metric name
};
CellSummary summarize_cell(const StudyReport& r, const Cell& c);

}  // namespace tweezers::study
