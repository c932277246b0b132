// tweezers-trials: the main job. Runs the whole multi-process pipeline under
// tweezers-launch, resets the simulator per trial over system/trial, and reports per
// scenario how often the hand catches the grain and why it fails.
#include <sys/stat.h>

#include <unistd.h>
#include <algorithm>
#include <atomic>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/idle_poll.hpp"
#include "common/run_main.hpp"
#include "common/trace_stamps.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/loop.hpp"
#include "runtime/node.hpp"
#include "runtime/observer.hpp"
#include "runtime/options.hpp"
#include "runtime/security_check.hpp"
#include "runtime/shutdown.hpp"
#include "services/trials/cycle_stats.hpp"
#include "services/trials/figures.hpp"
#include "services/trials/floor_priority.hpp"
#include "services/trials/outcome_stats.hpp"
#include "services/trials/pipeline_process.hpp"
#include "services/trials/progress.hpp"
#include "services/trials/readiness.hpp"
#include "services/trials/report.hpp"
#include "services/trials/run_configs.hpp"
#include "services/trials/seed_list.hpp"
#include "services/trials/trace_columns.hpp"
#include "services/trials/video_tap.hpp"

namespace fs = std::filesystem;
namespace tr = tweezers::runtime;
namespace msgs = tweezers::msgs;
using namespace tweezers::trials;
using tweezers::common::monotonic_ns;

namespace {

const std::vector<std::string> kScenarios = {"plane_slide", "upward", "downward"};

Outcome from_msg(msgs::TrialOutcome o) {
  switch (o) {
    case msgs::OUTCOME_GRASPED:
      return Outcome::kGrasped;
    case msgs::OUTCOME_FLIPPED:
      return Outcome::kFlipped;
    case msgs::OUTCOME_MISSED:
      return Outcome::kMissed;
    case msgs::OUTCOME_DROPPED:
      return Outcome::kDropped;
    case msgs::OUTCOME_TIMEOUT:
      return Outcome::kTimeout;
    case msgs::OUTCOME_LOST:
      return Outcome::kLost;
    default:
      return Outcome::kNoResult;
  }
}

// One frame of a trial's ground truth into its trajectory (figures.hpp).
void add_frame(Trajectory& tr, const msgs::GroundTruth& g) {
  const double nan = std::nan("");
  tr.t.push_back(g.sim_time());
  tr.target_u.push_back(g.target_visible() ? g.target_u() : nan);
  tr.target_v.push_back(g.target_visible() ? g.target_v() : nan);
  tr.tip_u.push_back(g.tip_u());
  tr.tip_v.push_back(g.tip_v());
  tr.target_x.push_back(g.target_pos().x());
  tr.target_z.push_back(g.target_pos().z());
  tr.tip_x.push_back(g.tip_pos().x());
  tr.tip_z.push_back(g.tip_pos().z());
  tr.visible.push_back(g.target_visible() ? 1 : 0);
  tr.on_table.push_back(g.tip_on_table() ? 1 : 0);
  tr.outcome.push_back(static_cast<int>(g.outcome()));
}

struct Options {
  std::vector<std::string> scenarios;
  int trials = 10;
  std::uint64_t seed = 1;
  bool realtime = false;
  bool json = false;
  bool attach = false;
  bool trace = false;
  std::string launch_file;
  std::string out_dir;
  double trial_timeout_s = 30.0;
  double ready_timeout_s = 60.0;
  double duration_s = 0.0;           // > 0: wall time per scenario instead of a trial count
  double camera_rate_hz = 0.0;       // > 0: real time at this rate instead of the launch file's
  int floor_priority = 0;            // SCHED_FIFO of the timer-floor loop; 0 = normal
  bool idle_poll = false;            // keep the CPUs out of halt (common/idle_poll.hpp)
  std::vector<std::uint64_t> seeds;  // --seeds: these trials instead of --trials derived ones
};

// The runner's readers: an observer's that wants every sample (outcomes, a whole trace),
// 4096 deep (a trial's worth of frames is queued between looks), tracking no liveliness
// (the monitor reports it).
tr::EntityOverrides observed(const std::string& topic, tr::Role role) {
  tr::EntityOverrides o =
      tr::observer_overrides(topic, role, /*every_sample=*/true, /*track_liveliness=*/false);
  o.depth = 4096;
  return o;
}

// The pipeline did not come up within --ready-timeout (it is still running).
class NotReady : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Runner {
 public:
  Runner(const Options& o, tr::Node& node, tr::ShutdownSignal& shutdown)
      : o_(o),
        node_(node),
        shutdown_(shutdown),
        trial_(
            node.make_writer<msgs::TrialControlPubSubType>(tr::topics::kTrial, tr::Role::kEvents)),
        truth_(node.make_reader<msgs::GroundTruthPubSubType>(
            tr::topics::kGroundTruth, tr::Role::kStatus,
            observed(tr::topics::kGroundTruth, tr::Role::kStatus))),
        state_(node.make_reader<msgs::JointStatePubSubType>(
            tr::topics::kJointState, tr::Role::kState,
            observed(tr::topics::kJointState, tr::Role::kState))),
        diag_(node.make_reader<msgs::DiagnosticsPubSubType>(
            tr::topics::kDiagnostics, tr::Role::kDiagnostics, {.depth = 64})) {
    if (o.trace) {
      features_.emplace(node.make_reader<msgs::FeaturesPubSubType>(
          tr::topics::kFeatures, tr::Role::kFeatures,
          observed(tr::topics::kFeatures, tr::Role::kFeatures)));
      status_.emplace(node.make_reader<msgs::ServoStatusPubSubType>(
          tr::topics::kServoStatus, tr::Role::kStatus,
          observed(tr::topics::kServoStatus, tr::Role::kStatus)));
    }
  }

  // Waits until every link of the pipeline is up on both of its sides: each node's
  // endpoints, from the match counts in its diagnostics (the sim, the tracker and the
  // servo must have reported), and the runner's own, against the endpoints on the other
  // side of each topic (readiness.hpp). With DDS Security a one-sided match is common at
  // start-up: a trial started then loses its first frames or waits for its trial message.
  void wait_ready(PipelineProcess* pipeline) {
    const std::uint64_t start = monotonic_ns();
    const std::uint64_t end = start + static_cast<std::uint64_t>(o_.ready_timeout_s * 1e9);
    // Once the links are up, one more diagnostics period (1 s) with them up: an observer
    // already on the domain (a recorder, a second monitor) reports in it, and is then
    // waited for too, so it gets a trial's first frame.
    constexpr std::uint64_t kSettleNs = 1'100'000'000ULL;
    // An observer's link (the monitor's, a recorder's) is waited for this long at most: a
    // stalled DDS Security handshake with it must not hold the cell's own links.
    constexpr std::uint64_t kObserverGraceNs = 10'000'000'000ULL;
    std::uint64_t up_since = 0;
    std::string missing;
    bool warned = false;
    while (monotonic_ns() < end && !shutdown_.requested()) {
      if (pipeline && !pipeline->running()) {
        throw std::runtime_error("the pipeline exited before it was ready; its log ends with:\n" +
                                 pipeline->log_tail());
      }
      const std::vector<Endpoint> all = endpoints();
      missing = unready_links(all, kCellNodes);
      const std::uint64_t now = monotonic_ns();
      if (!missing.empty() && now >= start + kObserverGraceNs &&
          unready_links(cell_endpoints(all), kCellNodes).empty()) {
        if (!warned) node_.log().warn("starting without an observer's links: %s", missing.c_str());
        warned = true;
        missing.clear();
      }
      if (!missing.empty()) {
        up_since = 0;
      } else if (up_since == 0) {
        up_since = now;
      } else if (now >= up_since + kSettleNs) {
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw NotReady("the pipeline did not come up within " + std::to_string(o_.ready_timeout_s) +
                   " s: " + missing +
                   (pipeline ? "; its log ends with:\n" + pipeline->log_tail() : std::string()));
  }

  // What the nodes of a pipeline that was stopped reported, forgotten.
  void forget_nodes() {
    pump_side_topics();
    counters_.clear();
    misses_by_reader_.clear();
  }

  TrialRecord run_trial(const std::string& scenario, std::uint64_t trial_id, std::uint64_t seed,
                        Trajectory* trajectory, PipelineProcess* pipeline) {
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
    const std::uint64_t end = t0 + static_cast<std::uint64_t>(o_.trial_timeout_s * 1e9);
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
        if (o_.trace) truth_rows_.push_back(g);
        ++r.frames;
        if (g.outcome() != msgs::OUTCOME_RUNNING) {
          r.outcome = from_msg(g.outcome());
          if (r.outcome == Outcome::kGrasped && g.first_visible_time() >= 0.0) {
            r.time_to_grasp_s = g.outcome_time() - g.first_visible_time();
          }
          r.wall_s = static_cast<double>(monotonic_ns() - t0) / 1e9;
          if (o_.trace) write_trace(scenario, trial_id);
          return r;
        }
      }
    }
    r.wall_s = static_cast<double>(monotonic_ns() - t0) / 1e9;
    return r;  // no_result
  }

  // One CSV row per frame: ground truth beside what the tracker saw and the servo did.
  void write_trace(const std::string& scenario, std::uint64_t trial_id) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pump_side_topics();
    const std::string path =
        o_.out_dir + "/trace_" + scenario + "_" + std::to_string(trial_id) + ".csv";
    std::ofstream f(path);
    f << "frame_seq,t,true_target_u,true_target_v,visible,true_tip_u,true_tip_v,tip_z,contact,"
         "tip_on_table,grip_force,tip_gap,target_valid,target_u,target_v,target_du,target_dv,"
         "tip_valid,tip_u,tip_v,target_sd_px,tip_sd_px,grasp,phase,error_u,error_v,gain,servo_grip,"
         "tracker_us,tracker_processing_us,sim_us,servo_us,command_us,e2e_us"
      << kTruthExtraHeader << ",outcome\n";
    for (const auto& g : truth_rows_) {
      f << g.frame_seq() << ',' << g.sim_time() << ',' << g.target_u() << ',' << g.target_v() << ','
        << g.target_visible() << ',' << g.tip_u() << ',' << g.tip_v() << ',' << g.tip_pos().z()
        << ',' << static_cast<int>(g.contact()) << ',' << g.tip_on_table() << ',' << g.grip_force()
        << ',' << g.tip_gap();
      const auto features = features_by_frame_.find(g.frame_seq());
      if (features != features_by_frame_.end()) {
        const auto& ft = features->second;
        f << ',' << ft.target().valid() << ',' << ft.target().u() << ',' << ft.target().v() << ','
          << ft.target().du() << ',' << ft.target().dv() << ',' << ft.tip().valid() << ','
          << ft.tip().u() << ',' << ft.tip().v() << ',' << ft.target().position_sd_px() << ','
          << ft.tip().position_sd_px();
      } else {
        f << ",,,,,,,,,,";
      }
      if (auto it = status_by_frame_.find(g.frame_seq()); it != status_by_frame_.end()) {
        const auto& st = it->second;
        f << ',' << static_cast<int>(st.grasp()) << ',' << st.phase() << ',' << st.error_u() << ','
          << st.error_v() << ',' << st.gain() << ',' << st.grip_force();
      } else {
        f << ",,,,,,";
      }
      // Where the frame's time went. From its features: frame written -> features
      // written, and the tracker's own share of it (the rest is the frame's delivery).
      // From the trace of the command that answered it as the sim applied it
      // (hand/joint_state's last_applied): exposure -> frame written, features -> command
      // written, command -> applied, and end to end.
      const auto interval = [&f](std::uint64_t from, std::uint64_t to) {
        f << ',';
        if (const auto d = tweezers::common::stamp_delta(from, to)) {
          f << static_cast<double>(*d) / 1e3;
        }
      };
      if (features != features_by_frame_.end()) {
        const auto& ft = features->second;
        interval(ft.trace().frame_pub_ns(), ft.trace().features_pub_ns());
        f << ',' << static_cast<double>(ft.processing_ns()) / 1e3;
      } else {
        f << ",,";
      }
      if (auto it = applied_by_frame_.find(g.frame_seq()); it != applied_by_frame_.end()) {
        const msgs::Trace& a = it->second;
        interval(a.exposure_ns(), a.frame_pub_ns());
        interval(a.features_pub_ns(), a.command_pub_ns());
        interval(a.command_pub_ns(), a.applied_ns());
        interval(a.exposure_ns(), a.applied_ns());
      } else {
        f << ",,,,";
      }
      write_truth_extra(f, g);
      f << ',' << static_cast<int>(g.outcome()) << '\n';
    }
    truth_rows_.clear();
    features_by_frame_.clear();
    status_by_frame_.clear();
    applied_by_frame_.clear();
  }

  void stop_trials() {
    msgs::TrialControl stop;
    stop.command(msgs::TRIAL_STOP);
    stop.stamp_ns(monotonic_ns());
    trial_.write(stop);
  }

  // Lockstep: where each frame's wall time went, since the last call.
  CycleBreakdown take_cycle() {
    pump_side_topics();
    return std::exchange(cycle_, {}).summarize();
  }

  // End-to-end latency samples (exposure -> command applied) since the last call.
  std::vector<double> take_latencies() { return std::exchange(latency_us_, {}); }

  // Deadline misses counted so far on every node's readers ("node r:topic"), from their
  // latest diagnostics.
  std::map<std::string, std::uint64_t> deadline_misses() {
    pump_side_topics();
    return misses_by_reader_;
  }

  // A counter summed over the nodes that report it, from their latest diagnostics.
  std::uint64_t counter_total(const std::string& name) {
    pump_side_topics();
    std::uint64_t total = 0;
    const std::string suffix = " " + name;
    for (const auto& [key, value] : counters_) {
      if (key.size() > suffix.size() &&
          key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
        total += value;
      }
    }
    return total;
  }

 private:
  void pump_side_topics() {
    if (features_) {
      msgs::Features f;
      while (features_->take(f)) features_by_frame_[f.trace().frame_seq()] = f;
      msgs::ServoStatus st;
      while (status_->take(st)) status_by_frame_[st.trace().frame_seq()] = st;
    }
    msgs::JointState s;
    while (state_.take(s)) {
      const auto& a = s.last_applied();
      // The sim clears last_applied when a trial starts: the next trace begins a new chain.
      if (a.applied_ns() == 0) chain_broken_ = true;
      if (a.frame_seq() == last_applied_seq_ || a.applied_ns() == 0 || a.exposure_ns() == 0)
        continue;
      last_applied_seq_ = a.frame_seq();
      if (o_.trace) applied_by_frame_[a.frame_seq()] = a;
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
    msgs::Diagnostics d;
    while (diag_.take(d)) {
      const std::string node = d.node().c_str();
      for (const auto& t : d.topics()) {
        const std::string topic = t.topic().c_str();
        if (topic.rfind("r:", 0) == 0) misses_by_reader_[node + " " + topic] = t.deadline_missed();
      }
      for (const auto& c : d.counters()) counters_[node + " " + c.name().c_str()] = c.value();
    }
  }

  // The nodes' endpoints as their latest diagnostics report them, and the runner's own.
  // The nodes whose links the cell runs on; the rest (monitor, recorder) observe.
  inline static const std::vector<std::string> kCellNodes{"sim", "tracker", "servo"};

  static std::vector<Endpoint> cell_endpoints(const std::vector<Endpoint>& all) {
    std::vector<Endpoint> out;
    for (const Endpoint& e : all) {
      if (e.node == "trials" ||
          std::find(kCellNodes.begin(), kCellNodes.end(), e.node) != kCellNodes.end()) {
        out.push_back(e);
      }
    }
    return out;
  }

  std::vector<Endpoint> endpoints() {
    pump_side_topics();
    std::vector<Endpoint> out = endpoints_from_counters(counters_);
    for (const auto& t : node_.health().topics()) {
      if (t.topic == tr::topics::kDiagnostics) continue;
      out.push_back({"trials", (t.is_writer ? "w:" : "r:") + t.topic, t.matched});
    }
    return out;
  }

  const Options& o_;
  tr::Node& node_;
  tr::ShutdownSignal& shutdown_;
  tr::Writer<msgs::TrialControlPubSubType> trial_;
  tr::Reader<msgs::GroundTruthPubSubType> truth_;
  tr::Reader<msgs::JointStatePubSubType> state_;
  tr::Reader<msgs::DiagnosticsPubSubType> diag_;
  std::optional<tr::Reader<msgs::FeaturesPubSubType>> features_;
  std::optional<tr::Reader<msgs::ServoStatusPubSubType>> status_;
  std::map<std::uint64_t, msgs::Features> features_by_frame_;
  std::map<std::uint64_t, msgs::ServoStatus> status_by_frame_;
  std::map<std::uint64_t, msgs::Trace> applied_by_frame_;  // --trace: frame_seq -> its chain
  std::uint64_t last_applied_seq_ = 0;
  CycleStats cycle_;
  bool chain_broken_ = true;
  std::vector<msgs::GroundTruth> truth_rows_;
  std::vector<double> latency_us_;
  std::map<std::string, std::uint64_t> misses_by_reader_;
  std::map<std::string, std::uint64_t> counters_;
};

std::string bin_dir() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().string();
}

}  // namespace

int main(int argc, char** argv) {
  tr::ShutdownSignal shutdown;
  tweezers::common::Cli cli(
      "tweezers-trials",
      "Runs simulated grasp trials of the whole pipeline (sim, tracker, servo, monitor as separate "
      "processes under tweezers-launch) and reports success rate, time to grasp, failure causes, "
      "deadline misses and end-to-end latency per scenario.");
  cli.option("scenario", "NAME", "plane_slide, upward, downward or all", "all");
  cli.option("trials", "N", "trials per scenario", "10");
  cli.option("duration", "S",
             "instead of --trials: run trials for S seconds of wall time in all, shared "
             "equally by the scenarios (for the real-time figures)");
  cli.option("camera-rate", "HZ",
             "real time: run the pipeline at this camera rate (deadlines, sim frames, servo "
             "period) instead of the launch file's");
  cli.option("seed", "S", "base seed; trial seeds derive from it", "1");
  cli.option("seeds", "LIST",
             "instead of --trials: run exactly these trial seeds (comma-separated), in order, "
             "per scenario");
  cli.flag("realtime", "run the sim at wall-clock rate (default: lockstep, deterministic)");
  cli.flag("json", "print the JSON report on stdout instead of the table");
  cli.option("launch", "FILE", "launch file of the pipeline", "config/launch/sim.yaml");
  cli.option("out", "DIR", "where the JSON report, plots and pipeline log go", "out/trials");
  cli.option("trial-timeout", "S", "wall-clock limit of one trial", "30");
  cli.option("ready-timeout", "S", "wall-clock limit for the pipeline to come up", "60");
  cli.flag("attach", "use an already running pipeline instead of launching one");
  cli.flag("trace",
           "write a CSV per trial (ground truth, features, servo status per frame) to --out");
  declare_video_options(cli);
  cli.flag("idle-poll",
           "keep every CPU out of its halt state while the trials run (one SCHED_IDLE "
           "spinner per CPU, pre-empted by any other work): on a virtual machine a halted "
           "vCPU's wake-up is the largest part of a hop's tail; costs the CPUs' idle time");
  cli.option("domain", "ID", "DDS domain id of the pipeline", "0");
  cli.option("qos", "FILE", "Fast DDS XML profiles (default: the project's)");
  cli.environment("FASTRTPS_DEFAULT_PROFILES_FILE",
                  "Fast DDS XML profiles when --qos is not given");
  cli.option("log-level", "LEVEL", "debug, info, warn, error or off", "warn");
  cli.option("floor-priority", "P",
             "real time: SCHED_FIFO priority of the timer-floor loop; 0 = normal scheduling "
             "(default: the highest rt_priority in --launch, the sim's 90 in "
             "config/launch/sim.yaml, so the floor is what the pipeline's threads get)");
  cli.option("security", "DIR",
             "DDS Security for the runner and every process it launches, each under its node "
             "name's identity (sets $TWEEZERS_SECURITY_DIR; config/security/README.md)");
  cli.epilog(
      "Exit status: 0 when every trial produced an outcome, 1 otherwise or on error, 2 on bad "
      "options.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  tweezers::common::Logger log("trials", tweezers::common::LogLevel::kWarn);
  return tweezers::common::run_main(log, [&]() -> int {
    tr::configure_logger(cli, log);
    Options o;
    const std::string scenario = cli.get("scenario");
    if (scenario == "all") {
      o.scenarios = kScenarios;
    } else if (std::find(kScenarios.begin(), kScenarios.end(), scenario) != kScenarios.end()) {
      o.scenarios = {scenario};
    } else {
      throw tweezers::common::CliError("--scenario '" + scenario +
                                       "' is not one of plane_slide, upward, downward, all");
    }
    o.trials = static_cast<int>(cli.get_int("trials"));
    if (o.trials < 1 || o.trials > 100000)
      throw tweezers::common::CliError("--trials must be 1..100000");
    o.seed = static_cast<std::uint64_t>(cli.get_int("seed"));
    if (cli.has("seeds")) {
      if (cli.has("duration")) throw tweezers::common::CliError("--seeds and --duration exclude");
      o.seeds = parse_seed_list(cli.get("seeds"));
      o.trials = static_cast<int>(o.seeds.size());
    }
    o.realtime = cli.has("realtime");
    o.json = cli.has("json");
    o.attach = cli.has("attach");
    o.trace = cli.has("trace");
    o.launch_file = cli.get("launch");
    o.out_dir = cli.get("out");
    if (cli.has("duration")) {
      o.duration_s = cli.get_double("duration");
      if (!(o.duration_s > 0.0 && o.duration_s <= 86400.0))
        throw tweezers::common::CliError("--duration must be in (0, 86400] seconds");
    }
    if (cli.has("camera-rate")) {
      o.camera_rate_hz = cli.get_double("camera-rate");
      if (!o.realtime)
        throw tweezers::common::CliError(
            "--camera-rate needs --realtime (lockstep runs at the scenarios' own rate)");
      if (!(o.camera_rate_hz >= 1.0 && o.camera_rate_hz <= 10000.0))
        throw tweezers::common::CliError("--camera-rate must be 1..10000 Hz");
    }
    o.idle_poll = cli.has("idle-poll");
    if (cli.has("floor-priority")) {
      o.floor_priority = static_cast<int>(cli.get_int("floor-priority"));
      if (o.floor_priority < 0 || o.floor_priority > 99)
        throw tweezers::common::CliError("--floor-priority must be 0..99");
    } else if (std::error_code fec;
               o.realtime && (!o.attach || fs::is_regular_file(o.launch_file, fec))) {
      // (Attached to a pipeline whose launch file is not here, the floor runs on normal
      // scheduling, which its line says.)
      o.floor_priority = tweezers::trials::top_rt_priority(o.launch_file);
    }
    o.trial_timeout_s = cli.get_double("trial-timeout");
    o.ready_timeout_s = cli.get_double("ready-timeout");
    const int domain = static_cast<int>(cli.get_int("domain"));
    const std::string qos = tr::resolve_qos_file(cli.get_or("qos", ""));
    if (cli.has("security")) {  // inherited by the launcher and, through it, every node
      ::setenv("TWEEZERS_SECURITY_DIR", fs::absolute(cli.get("security")).c_str(), 1);
      // A missing or bad file is refused before anything starts.
      if (const auto files = tr::resolve_security({}, "trials")) {
        tr::check_security_files(*files, static_cast<long long>(std::time(nullptr)));
      }
    }
    std::error_code ec;
    fs::create_directories(o.out_dir, ec);
    if (ec) throw std::runtime_error("cannot create --out '" + o.out_dir + "': " + ec.message());
    const VideoOptions video_options = read_video_options(cli, o.out_dir, o.realtime);
    if (video_options.enabled()) check_video_output(video_options);  // before any process starts

    std::optional<PipelineProcess> pipeline;
    std::vector<std::string> args;
    if (!o.attach) {
      if (!fs::is_regular_file(o.launch_file, ec)) {
        throw std::runtime_error("launch file '" + o.launch_file + "' does not exist");
      }
      // --exit-with-parent: a runner that dies (even by SIGKILL) takes the pipeline along.
      args = {bin_dir() + "/tweezers-launch",
              o.launch_file,
              "--exit-with-parent",
              "--domain",
              std::to_string(domain),
              "--qos",
              qos};
      if (o.realtime) {
        args.push_back("--set");
        args.push_back("sim.arg=--realtime");
        if (o.camera_rate_hz > 0.0) {
          args.push_back("--camera-rate");
          args.push_back(std::to_string(o.camera_rate_hz));
        }
      } else {
        // Lockstep runs at whatever pace the slowest process allows: wall-clock deadlines
        // mean nothing there; the sim counts commands that miss its lockstep timeout.
        args.push_back("--camera-rate");
        args.push_back("0");
      }
      pipeline.emplace(args, o.out_dir + "/pipeline.log");
    }
    // Before the runner's own participant, so the whole run, start-up included, is polled.
    std::optional<tweezers::common::IdlePoller> idle_poller;
    if (o.idle_poll) idle_poller.emplace(log);
    tr::Node node({.name = "trials", .domain_id = domain, .qos_file = qos}, log);
    Runner runner(o, node, shutdown);
    std::optional<VideoTap> video;
    if (video_options.enabled()) video.emplace(node.options(), video_options, log);
    if (!o.json) std::fprintf(stderr, "waiting for the pipeline (domain %d)...\n", domain);
    // A secured pipeline can come up with two participants whose authentication handshake
    // never ends (Fast DDS 2.9.1, docs/design/security-model.md): their link stays
    // unmatched on both sides. A launched pipeline that is not ready in time is started
    // once more, with a warning naming what was not up.
    for (int attempt = 1;; ++attempt) {
      try {
        runner.wait_ready(pipeline ? &*pipeline : nullptr);
        break;
      } catch (const NotReady& e) {
        if (!pipeline || attempt > 1) throw;
        log.warn("%s; starting the pipeline once more", e.what());
        pipeline.reset();
        runner.forget_nodes();
        pipeline.emplace(args, o.out_dir + "/pipeline.log");
      }
    }

    // In real time, a plain 1 kHz sleep loop runs beside the trials: its lateness is the
    // floor under any deadline figure on this machine.
    std::vector<double> floor_us;
    std::atomic<bool> trials_done{false};
    std::thread floor_thread;
    std::atomic<int> floor_priority{0};
    if (o.realtime) {
      floor_us.reserve(1 << 20);
      floor_thread = std::thread([&] {
        if (o.floor_priority > 0 && tr::apply_realtime({.fifo_priority = o.floor_priority}, log)) {
          floor_priority.store(o.floor_priority);
        }
        const std::uint64_t period = 1'000'000;
        std::uint64_t next = monotonic_ns() + period;
        while (!trials_done.load() && floor_us.size() < floor_us.capacity()) {
          tweezers::common::sleep_until_ns(next);
          const std::uint64_t now = monotonic_ns();
          floor_us.push_back(static_cast<double>(now - next) / 1e3);
          next += period;
          if (now > next) next = now + period;
        }
      });
    }
    Progress progress({.total_trials = o.scenarios.size() * static_cast<std::size_t>(o.trials),
                       .duration_s = o.duration_s},
                      isatty(STDERR_FILENO) != 0);
    std::size_t grasped = 0;
    std::vector<ScenarioSummary> summaries;
    std::vector<std::pair<std::string, std::vector<TrialRecord>>> all_records;
    std::vector<std::pair<std::string, Trajectory>> shown;
    std::vector<double> all_latency;
    std::size_t done = 0;
    bool all_decided = true;
    const std::uint64_t run_t0 = monotonic_ns();
    std::uint64_t trial_id = (monotonic_ns() / 1000) * 1000;  // unique across runner restarts
    for (std::size_t si = 0; si < o.scenarios.size() && !shutdown.requested(); ++si) {
      const std::string& name = o.scenarios[si];
      std::vector<TrialRecord> records;
      Trajectory first;
      const auto misses_before = runner.deadline_misses();
      const std::uint64_t frames_before = runner.counter_total("sim.frames_published");
      runner.take_latencies();
      runner.take_cycle();
      const std::uint64_t t0 = monotonic_ns();
      const double share_s = o.duration_s / static_cast<double>(o.scenarios.size());
      auto more = [&](int i) {
        if (shutdown.requested()) return false;
        if (o.duration_s > 0.0) return static_cast<double>(monotonic_ns() - t0) / 1e9 < share_s;
        return i < o.trials;
      };
      for (int i = 0; more(i); ++i) {
        const std::uint64_t seed = o.seeds.empty()
                                       ? trial_seed(o.seed, si, static_cast<std::uint64_t>(i))
                                       : o.seeds[static_cast<std::size_t>(i)];
        if (video) video->begin_trial({trial_id + 1, name, static_cast<std::size_t>(i), seed});
        records.push_back(runner.run_trial(name, ++trial_id, seed, i == 0 ? &first : nullptr,
                                           pipeline ? &*pipeline : nullptr));
        if (video) {
          video->end_trial(trial_id, outcome_name(records.back().outcome),
                           records.back().outcome == Outcome::kGrasped);
        }
        all_decided = all_decided && records.back().outcome != Outcome::kNoResult;
        grasped += records.back().outcome == Outcome::kGrasped ? 1 : 0;
        progress.update({++done, grasped, static_cast<double>(monotonic_ns() - run_t0) / 1e9,
                         name + ": " + outcome_name(records.back().outcome)});
      }
      const double wall = static_cast<double>(monotonic_ns() - t0) / 1e9;
      // Deadlines exist only in real time; their counts reach the runner in the nodes'
      // diagnostics, published once a second.
      if (o.realtime) std::this_thread::sleep_for(std::chrono::milliseconds(1100));
      std::map<std::string, std::uint64_t> misses_by_reader;
      std::uint64_t misses = 0;
      for (const auto& [reader, n] : runner.deadline_misses()) {
        const auto it = misses_before.find(reader);
        const std::uint64_t before = it == misses_before.end() ? 0 : it->second;
        if (n > before) misses_by_reader[reader] = n - before;
        misses += n > before ? n - before : 0;
      }
      auto latency = runner.take_latencies();
      all_latency.insert(all_latency.end(), latency.begin(), latency.end());
      summaries.push_back(summarize_trials(name, records, misses, latency, wall));
      ScenarioSummary& summary = summaries.back();
      summary.misses_by_reader = std::move(misses_by_reader);
      summary.frames_published = runner.counter_total("sim.frames_published") - frames_before;
      if (!o.realtime) summary.lockstep_cycle = runner.take_cycle();
      all_records.emplace_back(name, std::move(records));
      shown.emplace_back(name, std::move(first));
    }
    progress.finish({done, grasped, static_cast<double>(monotonic_ns() - run_t0) / 1e9, ""});
    runner.stop_trials();
    const bool video_ok = !video || video->finish(log);
    trials_done.store(true);
    if (floor_thread.joinable()) floor_thread.join();
    RunInfo info{o.seed,
                 o.realtime,
                 domain,
                 o.launch_file,
                 static_cast<double>(monotonic_ns() - run_t0) / 1e9,
                 o.realtime,
                 tweezers::common::summarize(floor_us),
                 floor_priority.load(),
                 o.idle_poll};
    // The launcher's restarts (not known when attached to a running pipeline).
    std::optional<RestartReport> restarts;
    if (pipeline) {
      restarts = read_launch_log(o.out_dir + "/pipeline.log");
      // A process that died near the end may still be in the launcher's backoff: wait for
      // the restart it announced (its delay and 2 s, at most 10 s), so that the report says
      // when it came back instead of "not back" for a restart made a moment later.
      if (const double pending = pending_restart_s(*restarts); pending >= 0.0) {
        const std::uint64_t until =
            monotonic_ns() + static_cast<std::uint64_t>(std::min(pending + 2.0, 10.0) * 1e9);
        while (pending_restart_s(*restarts) >= 0.0 && monotonic_ns() < until &&
               !shutdown.requested()) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          restarts = read_launch_log(o.out_dir + "/pipeline.log");
        }
      }
      mark_restart_overlaps(*restarts, all_records);
    }
    const double run_t0_s = static_cast<double>(run_t0) / 1e9;
    info.provenance = tweezers::common::collect_provenance(run_config_files(o.launch_file, qos));
    const auto write_report = [&](const std::vector<std::string>& plots) {
      const std::string json = format_json(info, summaries, all_records, plots,
                                           restarts ? &*restarts : nullptr, run_t0_s);
      std::ofstream f(o.out_dir + "/report.json");
      f << json << "\n";
      if (!f) throw std::runtime_error("cannot write " + o.out_dir + "/report.json");
      return json;
    };
    // The figures' script reads the report, whose list of plots it then completes.
    write_report({});
    write_figure_data(o.out_dir, shown, all_latency);
    const auto plots =
        write_figures(o.out_dir, plot_script_path(bin_dir()), shown, all_latency, log);
    const std::string json = write_report(plots);
    if (o.json) {
      std::puts(json.c_str());
    } else {
      std::printf("%s%s%s", format_table(summaries).c_str(), format_timer_floor(info).c_str(),
                  restarts ? format_restarts(*restarts, run_t0_s).c_str() : "");
      std::printf("mode: %s, seed %llu; report %s/report.json; plots:",
                  o.realtime ? "realtime" : "lockstep", static_cast<unsigned long long>(o.seed),
                  o.out_dir.c_str());
      for (const auto& p : plots) std::printf(" %s", p.c_str());
      std::printf("\n");
    }
    if (!all_decided) log.error("some trials produced no outcome within --trial-timeout");
    return all_decided && video_ok && !shutdown.requested() ? 0 : 1;
  });
}
