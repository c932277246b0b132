#pragma once
// The trial runner's DDS side: it starts and stops trials over system/trial and follows
// them on sim/ground_truth, and keeps what the rest of the pipeline says meanwhile
// (hand/joint_state's traces for the lockstep cycle and the end-to-end latency, the
// nodes' diagnostics, and with --trace vision/features and servo/status for the CSV).
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/shutdown.hpp"
#include "services/trials/cycle_stats.hpp"
#include "services/trials/diagnostics_tally.hpp"
#include "services/trials/figures.hpp"
#include "services/trials/options.hpp"
#include "services/trials/outcome_stats.hpp"
#include "services/trials/pipeline_process.hpp"
#include "services/trials/readiness.hpp"
#include "services/trials/trace_writer.hpp"

namespace tweezers::trials {

// The pipeline did not come up within --ready-timeout (it is still running).
class NotReady : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Runner {
 public:
  Runner(const Options& o, runtime::Node& node, runtime::ShutdownSignal& shutdown);

  // Waits until every link of the pipeline is up on both of its sides: each node's
  // endpoints, from the match counts in its diagnostics (the sim, the tracker and the
  // servo must have reported), and the runner's own, against the endpoints on the other
  // side of each topic (readiness.hpp). With DDS Security a one-sided match is common at
  // start-up: a trial started then loses its first frames or waits for its trial message.
  // Throws NotReady after --ready-timeout, std::runtime_error when the pipeline exited.
  void wait_ready(PipelineProcess* pipeline);
  // What the nodes of a pipeline that was stopped reported, forgotten.
  void forget_nodes();

  // Runs one trial to its outcome or --trial-timeout (then no_result). The trial's
  // ground truth goes into trajectory when given; with --trace its CSV is written.
  TrialRecord run_trial(const std::string& scenario, std::uint64_t trial_id, std::uint64_t seed,
                        Trajectory* trajectory, PipelineProcess* pipeline);
  void stop_trials();

  // Lockstep: where each frame's wall time went, since the last call.
  CycleBreakdown take_cycle();
  // End-to-end latency samples (exposure -> command applied) since the last call.
  std::vector<double> take_latencies() { return std::exchange(latency_us_, {}); }
  // Deadline misses counted so far on every node's readers ("node r:topic"), from their
  // latest diagnostics.
  NamedTotals deadline_misses();
  // A counter summed over the nodes that report it, from their latest diagnostics.
  std::uint64_t counter_total(const std::string& name);

 private:
  void pump_side_topics();
  void take_joint_states();
  void take_diagnostics();
  void write_trace(const std::string& scenario, std::uint64_t trial_id);
  // The nodes' endpoints as their latest diagnostics report them, and the runner's own.
  std::vector<Endpoint> endpoints();

  const Options& o_;
  runtime::Node& node_;
  runtime::ShutdownSignal& shutdown_;
  runtime::Writer<msgs::TrialControlPubSubType> trial_;
  runtime::Reader<msgs::GroundTruthPubSubType> truth_;
  runtime::Reader<msgs::JointStatePubSubType> state_;
  runtime::Reader<msgs::DiagnosticsPubSubType> diag_;
  std::optional<runtime::Reader<msgs::FeaturesPubSubType>> features_;
  std::optional<runtime::Reader<msgs::ServoStatusPubSubType>> status_;
  TraceWriter trace_;
  std::uint64_t last_applied_seq_ = 0;
  CycleStats cycle_;
  bool chain_broken_ = true;
  std::vector<double> latency_us_;
  DiagnosticsTally tally_;
};

}  // namespace tweezers::trials
