#include "services/trials/scenario_run.hpp"

#include <unistd.h>

#include <chrono>
#include <thread>

#include "common/clock.hpp"
#include "services/trials/progress.hpp"

namespace tweezers::trials {

using common::monotonic_ns;

namespace {

double seconds_since(std::uint64_t t0_ns) {
  return static_cast<double>(monotonic_ns() - t0_ns) / 1e9;
}

class ScenarioLoop {
 public:
  ScenarioLoop(const Options& o, Runner& runner, VideoTap* video, PipelineProcess* pipeline,
               const runtime::ShutdownSignal& shutdown)
      : o_(o),
        runner_(runner),
        video_(video),
        pipeline_(pipeline),
        shutdown_(shutdown),
        progress_({.total_trials = o.scenarios.size() * static_cast<std::size_t>(o.trials),
                   .duration_s = o.duration_s},
                  isatty(STDERR_FILENO) != 0) {
    r_.t0_ns = monotonic_ns();
    trial_id_ = (r_.t0_ns / 1000) * 1000;  // unique across runner restarts
  }

  RunResults run() {
    for (std::size_t si = 0; si < o_.scenarios.size() && !shutdown_.requested(); ++si) {
      run_scenario(si);
    }
    progress_.finish({r_.done, r_.grasped, seconds_since(r_.t0_ns), ""});
    return std::move(r_);
  }

 private:
  void run_scenario(std::size_t si) {
    const std::string& name = o_.scenarios[si];
    std::vector<TrialRecord> records;
    Trajectory first;
    const NamedTotals misses_before = runner_.deadline_misses();
    const std::uint64_t frames_before = runner_.counter_total("sim.frames_published");
    runner_.take_latencies();
    runner_.take_cycle();
    const std::uint64_t t0 = monotonic_ns();
    for (int i = 0;
         !shutdown_.requested() &&
         wants_trial(o_.trials, o_.duration_s, o_.scenarios.size(), i, seconds_since(t0));
         ++i) {
      records.push_back(run_trial(name, si, i, i == 0 ? &first : nullptr));
    }
    const double wall = seconds_since(t0);
    // Deadlines exist only in real time; their counts reach the runner in the nodes'
    // diagnostics, published once a second.
    if (o_.realtime) std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    MissesDelta misses = misses_since(misses_before, runner_.deadline_misses());
    const std::vector<double> latency = runner_.take_latencies();
    r_.latency_us.insert(r_.latency_us.end(), latency.begin(), latency.end());
    ScenarioSummary& summary =
        r_.summaries.emplace_back(summarize_trials(name, records, misses.total, latency, wall));
    summary.misses_by_reader = std::move(misses.by_reader);
    summary.frames_published = runner_.counter_total("sim.frames_published") - frames_before;
    if (!o_.realtime) summary.lockstep_cycle = runner_.take_cycle();
    r_.records.emplace_back(name, std::move(records));
    r_.shown.emplace_back(name, std::move(first));
  }

  TrialRecord run_trial(const std::string& name, std::size_t si, int i, Trajectory* first) {
    const std::uint64_t seed = seed_of(o_, si, static_cast<std::size_t>(i));
    if (video_) video_->begin_trial({trial_id_ + 1, name, static_cast<std::size_t>(i), seed});
    TrialRecord rec = runner_.run_trial(name, ++trial_id_, seed, first, pipeline_);
    if (video_) {
      video_->end_trial(trial_id_, outcome_name(rec.outcome), rec.outcome == Outcome::kGrasped);
    }
    r_.all_decided = r_.all_decided && rec.outcome != Outcome::kNoResult;
    r_.grasped += rec.outcome == Outcome::kGrasped ? 1 : 0;
    progress_.update(
        {++r_.done, r_.grasped, seconds_since(r_.t0_ns), name + ": " + outcome_name(rec.outcome)});
    return rec;
  }

  const Options& o_;
  Runner& runner_;
  VideoTap* video_;
  PipelineProcess* pipeline_;
  const runtime::ShutdownSignal& shutdown_;
  Progress progress_;
  RunResults r_;
  std::uint64_t trial_id_ = 0;
};

}  // namespace

RunResults run_scenarios(const Options& o, Runner& runner, VideoTap* video,
                         PipelineProcess* pipeline, const runtime::ShutdownSignal& shutdown) {
  return ScenarioLoop(o, runner, video, pipeline, shutdown).run();
}

}  // namespace tweezers::trials
