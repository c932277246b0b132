#include "services/servo/node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/clock.hpp"
#include "common/json.hpp"
#include "model/camera.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/lifecycle.hpp"
#include "runtime/lockstep_clock.hpp"
#include "runtime/options.hpp"
#include "runtime/role.hpp"
#include "runtime/trace_history.hpp"
#include "services/servo/config.hpp"
#include "services/servo/controller.hpp"
#include "services/servo/incarnation.hpp"
#include "services/servo/messages.hpp"

namespace tweezers::servo {
namespace {

namespace rt = runtime;

// What --check prints: the derived quantities a deployment should look at once.
void print_check(const Controller& ctl, const model::RobotModel& robot, bool json) {
  const GripForces& f = ctl.grip_forces();
  if (json) {
    common::JsonWriter j;
    j.begin_object();
    j.key("grip_force_air").value(f.air);
    j.key("grip_force_plane").value(f.plane);
    j.key("grip_force_close").value(f.close);
    j.key("task_joints").begin_array();
    for (int i = 0; i < robot.num_actuated(); ++i) {
      if (ctl.task_weights()(i) > 0.0)
        j.value(robot.actuated_joint_names()[static_cast<std::size_t>(i)]);
    }
    j.end_array();
    j.key("model_hash").value(static_cast<std::uint64_t>(robot.model_hash()));
    j.end_object();
    std::puts(j.str().c_str());
    return;
  }
  std::printf("grip force [N]: air %.3f  plane %.3f  close %.3f\n", f.air, f.plane, f.close);
  std::printf("task joints:");
  for (int i = 0; i < robot.num_actuated(); ++i) {
    if (ctl.task_weights()(i) > 0.0) {
      std::printf(" %s", robot.actuated_joint_names()[static_cast<std::size_t>(i)].c_str());
    }
  }
  std::printf("\nmodel hash: %u\n", robot.model_hash());
}

// A features sample is answered in the thread that delivers it (a context switch less per
// frame than waking the host's); the host's thread hears system/trial and holds when
// features stop.
//
// --camera-rate 0 is lockstep simulation: time is the image clock (the frames' own
// stamps), so freshness is judged against the frame being answered, the joint state is
// the one published with that frame, and a slow frame is the simulator's lockstep timeout
// to count, not a reason to hold. The same seed then gives the same commands. The sim
// publishes a frame's state before the frame, so it is nearly always in first; features
// whose state is not in yet are kept, not waited for in the delivery thread, and the
// host's thread answers them once it is in (it looks every kStatePollNs), or with the
// newest state there is after LockstepClock::kStateWaitNs.
class ServoNode final : public rt::LifecycleNode {
  static constexpr std::uint64_t kStatePollNs = 1'000'000;

 public:
  ServoNode(const ServoConfig& config, const rt::NodeOptions& options,
            const model::RobotModel& robot, Controller& ctl, common::Logger& log)
      : log_(log),
        robot_(robot),
        ctl_(ctl),
        options_(options),
        wait_ns_(config.freshness.max_feature_age_ns),
        image_clock_(options.deadlines.camera_rate_hz <= 0.0) {}

  void configure(rt::Node& node) override;
  void activate(rt::LifecycleHost& host) override;
  void reset(const msgs::TrialControl& trial) override;
  std::uint64_t tick(runtime::StateLock& lock, std::uint64_t now_ns) override;
  void deactivate() override { node_->publish_diagnostics(); }

 private:
  void on_features(const msgs::Features& f);
  void answer_waiting(std::uint64_t now_ns);
  void answer(const msgs::Features& f);
  void write_status(const msgs::Trace& trace, std::uint64_t now_ns);
  // Real time: the newest joint state, taken here (no delivery callback on the reader
  // then). Lockstep: they come by on_joint_state, and this reader is not called into.
  void take_joints() {
    if (joints_->take_latest(js_msg_)) have_joints_ = true;
  }
  bool state_in(const msgs::Features& f) const {
    return have_joints_ &&
           rt::LockstepClock::state_matches(js_msg_.stamp_ns(), f.trace().exposure_ns());
  }

  common::Logger& log_;
  const model::RobotModel& robot_;
  Controller& ctl_;
  const rt::NodeOptions options_;
  const std::uint64_t wait_ns_;
  const bool image_clock_;
  rt::LockstepClock clock_;  // the follower's side: which frame was answered
  rt::Node* node_ = nullptr;
  std::optional<rt::Reader<msgs::FeaturesPubSubType>> features_;
  std::optional<rt::Reader<msgs::JointStatePubSubType>> joints_;
  std::optional<rt::Writer<msgs::JointCommandPubSubType>> commands_;
  std::optional<rt::Writer<msgs::ServoStatusPubSubType>> statuses_;
  rt::NamedCounter* stale_ = nullptr;
  rt::NamedCounter* missing_ = nullptr;
  rt::NamedCounter* bad_ = nullptr;
  rt::NamedCounter* hash_mismatch_ = nullptr;
  rt::NamedCounter* resets_ = nullptr;
  msgs::JointState js_msg_;
  msgs::JointCommand cmd_msg_;
  msgs::ServoStatus status_msg_;
  msgs::Trace last_trace_;
  CommandOut cmd_;
  StatusOut status_;
  std::optional<msgs::Features> waiting_;  // lockstep: features whose joint state is not in
  std::uint64_t waiting_until_ns_ = 0;
  bool have_joints_ = false;
  bool acting_ = false;  // last command was a velocity command
  bool awaiting_first_features_ = false;
  std::uint64_t seq_ = 0;
  std::uint64_t last_input_ns_ = common::monotonic_ns();  // features or a trial message
};

void ServoNode::configure(rt::Node& node) {
  node_ = &node;
  features_.emplace(
      node.make_reader<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures));
  joints_.emplace(
      node.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState));
  // The command writer offers the deadline its readers request (the runtime's policy,
  // three frame periods), as every writer does: an offer of one period would count a miss
  // at each command's ordinary jitter. The bridge's own hold on a late command is its
  // supervisor's (safety.command_deadline_ms), not this.
  commands_.emplace(node.make_writer<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                   rt::Role::kCommand));
  statuses_.emplace(node.make_writer<msgs::ServoStatusPubSubType>(
      rt::topics::kServoStatus, rt::Role::kStatus, {.depth = rt::kTrialHistoryDepth}));
  stale_ = &node.counter("stale_features");
  missing_ = &node.counter("features_missing");
  bad_ = &node.counter("bad_input");
  hash_mismatch_ = &node.counter("model_hash_mismatch");
  resets_ = &node.counter("trial_resets");
}

void ServoNode::activate(rt::LifecycleHost& host) {
  node_->start_diagnostics();
  log_.info("servo on domain %d: %d joints, grip air %.2f N, plane %.2f N, close %.2f N",
            options_.domain_id, ctl_.num_joints(), ctl_.grip_forces().air, ctl_.grip_forces().plane,
            ctl_.grip_forces().close);
  // Every command of this process carries it (to_msg leaves it as set here).
  cmd_msg_.incarnation(new_incarnation());
  log_.info("servo incarnation %016llx", static_cast<unsigned long long>(cmd_msg_.incarnation()));
  last_input_ns_ = common::monotonic_ns();
  host.answer<rt::Take::kLatest>(*features_, [this](const msgs::Features& f) { on_features(f); });
}

// Both a delivery and the host's thread take trial messages before anything else, so a
// trial's start is applied before the first features that follow it.
void ServoNode::reset(const msgs::TrialControl& trial) {
  last_input_ns_ = common::monotonic_ns();
  if (trial.command() != msgs::TRIAL_START && trial.command() != msgs::TRIAL_STOP) return;
  ctl_.reset(trial.trial_id());
  resets_->add();
  acting_ = false;
  log_.info("trial %llu %s (%s): reset", static_cast<unsigned long long>(trial.trial_id()),
            trial.command() == msgs::TRIAL_START ? "start" : "stop", trial.scenario().c_str());
  // Published at once so the simulator sees the reset before the first frame; in lockstep
  // only once the tracker's features can reach us (the simulator starts the trial on this
  // status, and a first frame whose features go nowhere costs a lockstep timeout).
  ctl_.missed_deadline(cmd_, status_);
  if (!image_clock_ || features_->matched() > 0) {
    write_status(msgs::Trace{}, common::monotonic_ns());
  }
  awaiting_first_features_ = trial.command() == msgs::TRIAL_START;
}

void ServoNode::on_features(const msgs::Features& f) {
  last_input_ns_ = common::monotonic_ns();
  awaiting_first_features_ = false;
  take_joints();
  if (image_clock_) {
    // Lockstep resends a trial's first frame when no command answered it: the same answer
    // again, so the controller steps once per frame whatever copy got through.
    clock_.follow(ctl_.trial_id());
    if (clock_.is_repeat(f.trace().frame_seq())) {
      commands_->write(cmd_msg_);
      statuses_->write(status_msg_);
      return;
    }
    const bool same_frame = waiting_ && waiting_->trace().frame_seq() == f.trace().frame_seq();
    if (waiting_ && !same_frame) {
      // An older frame still waiting for its state is answered first, as it came first.
      answer(*waiting_);
      waiting_.reset();
    }
    if (!state_in(f)) {
      if (!same_frame) waiting_until_ns_ = last_input_ns_ + rt::LockstepClock::kStateWaitNs;
      waiting_ = f;
      return;
    }
    waiting_.reset();
  }
  answer(f);
}

void ServoNode::answer(const msgs::Features& f) {
  const std::uint64_t now = image_clock_ ? f.trace().exposure_ns() : common::monotonic_ns();
  StepResult r = StepResult::kStaleJointState;
  if (!have_joints_) {
    ctl_.missed_deadline(cmd_, status_);
  } else if (js_msg_.model_hash() != robot_.model_hash()) {
    hash_mismatch_->add();
    ctl_.missed_deadline(cmd_, status_);
    r = StepResult::kBadInput;
  } else {
    r = ctl_.step(from_msg(f), from_msg(js_msg_), now, cmd_, status_);
  }
  if (r == StepResult::kStaleFeatures || r == StepResult::kStaleJointState) {
    stale_->add();
  } else if (r == StepResult::kBadInput) {
    bad_->add();
  }
  acting_ = cmd_.mode == CommandMode::kVelocity;
  last_trace_ = f.trace();
  clock_.answered(f.trace().frame_seq());
  const std::uint64_t pub = common::monotonic_ns();
  to_msg(cmd_, f.trace(), ++seq_, robot_.model_hash(), pub, cmd_msg_);
  commands_->write(cmd_msg_);
  write_status(cmd_msg_.trace(), pub);
}

void ServoNode::write_status(const msgs::Trace& trace, std::uint64_t now_ns) {
  to_msg(status_, trace, ctl_.trial_id(), now_ns, status_msg_);
  statuses_->write(status_msg_);
}

// Lockstep: features kept for their joint state are answered once it is in, or with the
// newest state there is once LockstepClock::kStateWaitNs has passed.
void ServoNode::answer_waiting(std::uint64_t now_ns) {
  if (!waiting_ || (!state_in(*waiting_) && now_ns < waiting_until_ns_)) return;
  answer(*waiting_);
  waiting_.reset();
}

std::uint64_t ServoNode::tick(runtime::StateLock&, std::uint64_t now) {
  take_joints();
  answer_waiting(now);
  // While features wait for their state, the host's thread looks again every millisecond.
  const std::uint64_t waiting_left = waiting_ ? kStatePollNs : wait_ns_;
  if (now < last_input_ns_ + wait_ns_) {
    return std::min(last_input_ns_ + wait_ns_ - now, waiting_left);
  }
  // Neither features nor a trial message within the freshness age; look again one age
  // later.
  last_input_ns_ = now;
  // The reset status may have gone out before the simulator's reader matched ours (the
  // first trial after start-up): say it again until the trial's frames come.
  if (awaiting_first_features_ && features_->matched() > 0) write_status(msgs::Trace{}, now);
  // No features within the freshness age: stop rather than keep the last velocity.
  if (acting_ && !image_clock_) {
    missing_->add();
    ctl_.missed_deadline(cmd_, status_);
    to_msg(cmd_, last_trace_, ++seq_, robot_.model_hash(), now, cmd_msg_);
    commands_->write(cmd_msg_);
    write_status(last_trace_, now);
    acting_ = false;
  }
  return std::min(wait_ns_, waiting_left);
}

}  // namespace

int run_node(const common::Cli& cli, common::Logger& log, runtime::ShutdownSignal& shutdown) {
  ServoConfig config = load_servo_config_file(cli.get("config"));
  rt::NodeOptions options = rt::node_options(cli);
  // In real time the frames come at the deployment's camera rate, whatever servo.yaml
  // assumed: the acceleration limits and the grasp timing are per frame period.
  if (options.deadlines.camera_rate_hz > 0.0 &&
      std::abs(options.deadlines.camera_rate_hz * config.frame_period_s - 1.0) > 1e-6) {
    log.info("frame period from the camera rate %.1f Hz (%s says %.1f Hz)",
             options.deadlines.camera_rate_hz, config.source.c_str(), 1.0 / config.frame_period_s);
    config.frame_period_s = 1.0 / options.deadlines.camera_rate_hz;
  }
  const model::RobotModel robot = model::RobotModel::from_urdf_file(config.urdf_path);
  const model::Camera camera = model::Camera::from_yaml_file(config.camera_path);
  const model::GripModel grip = model::grip_model_from_yaml_file(config.tool_path);
  Controller ctl(config, robot, camera, grip);
  if (cli.has("check")) {
    print_check(ctl, robot, cli.has("json"));
    return 0;
  }
  rt::LifecycleHost host(
      options, log, shutdown,
      {.first_wait = std::chrono::nanoseconds(config.freshness.max_feature_age_ns)});
  ServoNode servo(config, options, robot, ctl, log);
  return host.run(servo);
}

}  // namespace tweezers::servo
