#include "services/trials/runner.hpp"

#include <chrono>
#include <thread>

#include "common/clock.hpp"
#include "runtime/observer.hpp"
#include "services/trials/truth_frames.hpp"

namespace tweezers::trials {

namespace tr = runtime;
using common::monotonic_ns;

namespace {

// The runner's readers: an observer's that wants every sample (outcomes, a whole trace),
// 4096 deep (a trial's worth of frames is queued between looks), tracking no liveliness
// (the monitor reports it).
tr::EntityOverrides observed(const std::string& topic, tr::Role role) {
  tr::EntityOverrides o =
      tr::observer_overrides(topic, role, /*every_sample=*/true, /*track_liveliness=*/false);
  o.depth = 4096;
  return o;
}

std::uint64_t after_s(std::uint64_t from_ns, double s) {
  return from_ns + static_cast<std::uint64_t>(s * 1e9);
}

double seconds_since(std::uint64_t t0_ns) {
  return static_cast<double>(monotonic_ns() - t0_ns) / 1e9;
}

}  // namespace

Runner::Runner(const Options& o, tr::Node& node, tr::ShutdownSignal& shutdown)
    : o_(o),
      node_(node),
      shutdown_(shutdown),
      trial_(node.make_writer<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents)),
      truth_(node.make_reader<msgs::GroundTruthPubSubType>(
          tr::topics::kGroundTruth, tr::Role::kStatus,
          observed(tr::topics::kGroundTruth, tr::Role::kStatus))),
      state_(node.make_reader<msgs::JointStatePubSubType>(
          tr::topics::kJointState, tr::Role::kState,
          observed(tr::topics::kJointState, tr::Role::kState))),
      diag_(node.make_reader<msgs::DiagnosticsPubSubType>(tr::topics::kDiagnostics,
                                                          tr::Role::kDiagnostics, {.depth = 64})) {
  if (o.trace) {
    features_.emplace(node.make_reader<msgs::FeaturesPubSubType>(
        tr::topics::kFeatures, tr::Role::kFeatures,
        observed(tr::topics::kFeatures, tr::Role::kFeatures)));
    status_.emplace(node.make_reader<msgs::ServoStatusPubSubType>(
        tr::topics::kServoStatus, tr::Role::kStatus,
        observed(tr::topics::kServoStatus, tr::Role::kStatus)));
  }
}

void Runner::wait_ready(PipelineProcess* pipeline) {
  const std::uint64_t start = monotonic_ns();
  const std::uint64_t end = after_s(start, o_.ready_timeout_s);
  ReadyGate gate(start);
  while (monotonic_ns() < end && !shutdown_.requested()) {
    if (pipeline && !pipeline->running()) {
      throw std::runtime_error("the pipeline exited before it was ready; its log ends with:\n" +
                               pipeline->log_tail());
    }
    const std::vector<Endpoint> all = endpoints();
    const bool ready = gate.update(all, monotonic_ns());
    if (const std::string w = gate.take_observer_warning(); !w.empty()) {
      node_.log().warn("starting without an observer's links: %s", w.c_str());
    }
    if (ready) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw NotReady("the pipeline did not come up within " + std::to_string(o_.ready_timeout_s) +
                 " s: " + gate.missing() +
                 (pipeline ? "; its log ends with:\n" + pipeline->log_tail() : std::string()));
}

void Runner::forget_nodes() {
  pump_side_topics();
  tally_.clear();
}

TrialRecord Runner::run_trial(const std::string& scenario, std::uint64_t trial_id,
                              std::uint64_t seed, Trajectory* trajectory,
                              PipelineProcess* pipeline) {
  TrialRecord r;
  r.trial_id = trial_id;
  r.seed = seed;
  msgs::TrialControl start;
  start.trial_id(trial_id);
  start.command(msgs::TRIAL_START);
  start.scenario(scenario.c_str());
  start.seed(seed);
  start.stamp_ns(monotonic_ns());
  const std::uint64_t t0 = monotonic_ns();
  r.started_ns = t0;
  trial_.write(start);
  const std::uint64_t end = after_s(t0, o_.trial_timeout_s);
  msgs::GroundTruth g;
  while (monotonic_ns() < end && !shutdown_.requested()) {
    pump_side_topics();
    if (!truth_.wait(std::chrono::milliseconds(20))) {
      if (pipeline && !pipeline->running()) {
        throw std::runtime_error("the pipeline exited during a trial; its log ends with:\n" +
                                 pipeline->log_tail());
      }
      continue;
    }
    while (truth_.take(g)) {
      if (g.trial_id() != trial_id) continue;
      if (trajectory) add_frame(*trajectory, g);
      if (o_.trace) trace_.add_truth(g);
      ++r.frames;
      if (g.outcome() != msgs::OUTCOME_RUNNING) {
        decide(r, g);
        r.wall_s = seconds_since(t0);
        if (o_.trace) write_trace(scenario, trial_id);
        return r;
      }
    }
  }
  r.wall_s = seconds_since(t0);
  return r;  // no_result
}

void Runner::write_trace(const std::string& scenario, std::uint64_t trial_id) {
  // The trial's last features and statuses are still on their way.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  pump_side_topics();
  const std::string path =
      o_.out_dir + "/trace_" + scenario + "_" + std::to_string(trial_id) + ".csv";
  if (!trace_.write_file(path)) node_.log().warn("cannot write the trace %s", path.c_str());
  trace_.clear();
}

void Runner::stop_trials() {
  msgs::TrialControl stop;
  stop.command(msgs::TRIAL_STOP);
  stop.stamp_ns(monotonic_ns());
  trial_.write(stop);
}

CycleBreakdown Runner::take_cycle() {
  pump_side_topics();
  return std::exchange(cycle_, {}).summarize();
}

NamedTotals Runner::deadline_misses() {
  pump_side_topics();
  return tally_.misses_by_reader();
}

std::uint64_t Runner::counter_total(const std::string& name) {
  pump_side_topics();
  return tally_.counter_total(name);
}

void Runner::pump_side_topics() {
  if (features_) {
    msgs::Features f;
    while (features_->take(f)) trace_.add_features(f);
    msgs::ServoStatus st;
    while (status_->take(st)) trace_.add_status(st);
  }
  take_joint_states();
  take_diagnostics();
}

void Runner::take_joint_states() {
  msgs::JointState s;
  while (state_.take(s)) {
    const auto& a = s.last_applied();
    // The sim clears last_applied when a trial starts: the next trace begins a new chain.
    if (a.applied_ns() == 0) chain_broken_ = true;
    if (a.frame_seq() == last_applied_seq_ || a.applied_ns() == 0 || a.exposure_ns() == 0) continue;
    last_applied_seq_ = a.frame_seq();
    if (o_.trace) trace_.add_applied(a);
    if (!o_.realtime) {
      cycle_.add({a.frame_seq(), a.exposure_ns(), a.frame_pub_ns(), a.features_pub_ns(),
                  a.command_pub_ns(), a.applied_ns()},
                 std::exchange(chain_broken_, false));
    }
    // Lockstep stamps frames on the image clock, not the wall clock: no latency there.
    if (o_.realtime && a.applied_ns() > a.exposure_ns()) {
      latency_us_.push_back(static_cast<double>(a.applied_ns() - a.exposure_ns()) / 1e3);
    }
  }
}

void Runner::take_diagnostics() {
  msgs::Diagnostics d;
  while (diag_.take(d)) {
    const std::string node = d.node().c_str();
    for (const auto& t : d.topics())
      tally_.set_topic_misses(node, t.topic().c_str(), t.deadline_missed());
    for (const auto& c : d.counters()) tally_.set_counter(node, c.name().c_str(), c.value());
  }
}

std::vector<Endpoint> Runner::endpoints() {
  pump_side_topics();
  std::vector<Endpoint> out = endpoints_from_counters(tally_.counters());
  for (const auto& t : node_.health().topics()) {
    if (t.topic == tr::topics::kDiagnostics) continue;
    out.push_back({"trials", (t.is_writer ? "w:" : "r:") + t.topic, t.matched});
  }
  return out;
}

}  // namespace tweezers::trials
