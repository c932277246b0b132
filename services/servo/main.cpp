// tweezers-servo: binds the servo's control step to its topics. Per features message:
// one hand/joint_command (the features' trace, command_pub_ns filled) and one
// servo/status. No features within the freshness age: a hold command, counted.
#include "services/servo/component.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>

#include "common/cli.hpp"
#include "common/clock.hpp"
#include "common/json.hpp"
#include "common/log.hpp"
#include "common/run_main.hpp"
#include "model/camera.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/options.hpp"
#include "runtime/role.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/trace_history.hpp"
#include "services/servo/config.hpp"
#include "services/servo/controller.hpp"
#include "services/servo/incarnation.hpp"
#include "services/servo/messages.hpp"

namespace {

using namespace tweezers;
namespace rt = tweezers::runtime;

// What --check prints: the derived quantities a deployment should look at once.
void print_check(const servo::Controller& ctl, const model::RobotModel& robot, bool json) {
  const servo::GripForces& f = ctl.grip_forces();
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

int run(const common::Cli& cli, common::Logger& log, rt::ShutdownSignal& shutdown) {
  servo::ServoConfig config = servo::load_servo_config_file(cli.get("config"));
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
  servo::Controller ctl(config, robot, camera, grip);
  if (cli.has("check")) {
    print_check(ctl, robot, cli.has("json"));
    return 0;
  }

  rt::Node node(options, log);
  auto features =
      node.make_reader<msgs::FeaturesPubSubType>(rt::topics::kFeatures, rt::Role::kFeatures);
  auto joints =
      node.make_reader<msgs::JointStatePubSubType>(rt::topics::kJointState, rt::Role::kState);
  auto trials =
      node.make_reader<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents);
  // The command's deadline is one frame period: the bridge holds when it is
  // missed. With deadlines off (lockstep simulation) it has none either.
  rt::EntityOverrides command_qos;
  // The period comes from the node's camera rate, the one rate every node derives its
  // deadlines from, so the bridge's requested deadline (3 periods) always matches.
  if (options.deadlines.camera_rate_hz > 0.0) {
    command_qos.deadline =
        std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / options.deadlines.camera_rate_hz));
  }
  auto commands = node.make_writer<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                 rt::Role::kCommand, command_qos);
  auto statuses = node.make_writer<msgs::ServoStatusPubSubType>(
      rt::topics::kServoStatus, rt::Role::kStatus, {.depth = rt::kTrialHistoryDepth});
  rt::NamedCounter& stale = node.counter("stale_features");
  rt::NamedCounter& missing = node.counter("features_missing");
  rt::NamedCounter& bad = node.counter("bad_input");
  rt::NamedCounter& hash_mismatch = node.counter("model_hash_mismatch");
  rt::NamedCounter& resets = node.counter("trial_resets");
  node.start_diagnostics();
  log.info("servo on domain %d: %d joints, grip air %.2f N, plane %.2f N, close %.2f N",
           options.domain_id, ctl.num_joints(), ctl.grip_forces().air, ctl.grip_forces().plane,
           ctl.grip_forces().close);

  // Guards the controller and the messages below: a features sample is answered in the
  // thread that delivers it (Reader::on_data, a context switch less per frame than
  // waking this one); this thread hears system/trial and holds when features stop.
  std::mutex state_mutex;
  msgs::JointState js_msg;
  msgs::TrialControl trial;
  msgs::JointCommand cmd_msg;
  msgs::ServoStatus status_msg;
  msgs::Trace last_trace;
  servo::CommandOut cmd;
  servo::StatusOut status;
  bool have_joints = false;
  bool acting = false;  // last command was a velocity command
  bool awaiting_first_features = false;
  std::uint64_t seq = 0;
  // Every command of this process carries it (to_msg leaves it as set here).
  cmd_msg.incarnation(servo::new_incarnation());
  log.info("servo incarnation %016llx", static_cast<unsigned long long>(cmd_msg.incarnation()));
  const std::uint64_t wait_ns = config.freshness.max_feature_age_ns;
  std::uint64_t last_input_ns = common::monotonic_ns();  // features or a trial message
  // --camera-rate 0 is lockstep simulation: time is the image clock (the frames' own
  // stamps), so freshness is judged against the frame being answered, the joint state is
  // the one published with that frame, and a slow frame is the simulator's lockstep
  // timeout to count, not a reason to hold. The same seed then gives the same commands.
  const bool image_clock = options.deadlines.camera_rate_hz <= 0.0;

  // True when a trial message was taken. Both threads call it before anything else, so a
  // trial's start is applied before the first features that follow it.
  const auto take_trial_messages = [&] {
    bool any = false;
    while (trials.take(trial)) {
      any = true;
      if (trial.command() != msgs::TRIAL_START && trial.command() != msgs::TRIAL_STOP) continue;
      ctl.reset(trial.trial_id());
      resets.add();
      acting = false;
      log.info("trial %llu %s (%s): reset", static_cast<unsigned long long>(trial.trial_id()),
               trial.command() == msgs::TRIAL_START ? "start" : "stop", trial.scenario().c_str());
      // Published at once so the simulator sees the reset before the first frame; in
      // lockstep only once the tracker's features can reach us (the simulator starts
      // the trial on this status, and a first frame whose features go nowhere costs a
      // lockstep timeout).
      ctl.missed_deadline(cmd, status);
      if (!image_clock || features.matched() > 0) {
        servo::to_msg(status, msgs::Trace{}, ctl.trial_id(), common::monotonic_ns(), status_msg);
        statuses.write(status_msg);
      }
      awaiting_first_features = trial.command() == msgs::TRIAL_START;
    }
    return any;
  };

  const auto answer_features = [&] {
    // Taken before the state is locked (lock order: see Reader::on_data).
    msgs::Features f_msg;
    if (!features.take_latest(f_msg)) return;
    std::lock_guard lock(state_mutex);
    take_trial_messages();
    last_input_ns = common::monotonic_ns();
    awaiting_first_features = false;
    if (joints.take_latest(js_msg)) have_joints = true;
    // Lockstep resends a trial's first frame when no command answered it: the same
    // answer again, so the controller steps once per frame whatever copy got through.
    if (image_clock && seq > 0 && f_msg.trace().frame_seq() == cmd_msg.trace().frame_seq() &&
        ctl.trial_id() == status_msg.trial_id()) {
      commands.write(cmd_msg);
      statuses.write(status_msg);
      return;
    }
    if (image_clock) {
      // The sim publishes a frame's joint state before the frame, so this rarely waits.
      const std::uint64_t give_up = common::monotonic_ns() + 500'000'000ULL;
      while ((!have_joints || js_msg.stamp_ns() < f_msg.trace().exposure_ns()) &&
             common::monotonic_ns() < give_up && !shutdown.requested()) {
        if (joints.wait(std::chrono::milliseconds(1)) && joints.take_latest(js_msg)) {
          have_joints = true;
        }
      }
    }
    const std::uint64_t now = image_clock ? f_msg.trace().exposure_ns() : common::monotonic_ns();
    servo::StepResult r = servo::StepResult::kStaleJointState;
    if (!have_joints) {
      ctl.missed_deadline(cmd, status);
    } else if (js_msg.model_hash() != robot.model_hash()) {
      hash_mismatch.add();
      ctl.missed_deadline(cmd, status);
      r = servo::StepResult::kBadInput;
    } else {
      r = ctl.step(servo::from_msg(f_msg), servo::from_msg(js_msg), now, cmd, status);
    }
    if (r == servo::StepResult::kStaleFeatures || r == servo::StepResult::kStaleJointState) {
      stale.add();
    } else if (r == servo::StepResult::kBadInput) {
      bad.add();
    }
    acting = cmd.mode == servo::CommandMode::kVelocity;
    last_trace = f_msg.trace();
    const std::uint64_t pub = common::monotonic_ns();
    servo::to_msg(cmd, f_msg.trace(), ++seq, robot.model_hash(), pub, cmd_msg);
    commands.write(cmd_msg);
    servo::to_msg(status, cmd_msg.trace(), ctl.trial_id(), pub, status_msg);
    statuses.write(status_msg);
  };

  const auto answering = features.on_data(answer_features);
  while (!shutdown.requested()) {
    std::uint64_t due = 0;
    {
      std::lock_guard lock(state_mutex);
      due = last_input_ns + wait_ns;
    }
    const std::uint64_t before = common::monotonic_ns();
    if (before < due) trials.wait(std::chrono::nanoseconds(due - before));
    std::lock_guard lock(state_mutex);
    if (joints.take_latest(js_msg)) have_joints = true;
    const std::uint64_t now = common::monotonic_ns();
    if (take_trial_messages()) {
      last_input_ns = now;
      continue;
    }
    if (now < last_input_ns + wait_ns) continue;
    // Neither features nor a trial message within the freshness age; look again one age
    // later.
    last_input_ns = now;
    // The reset status may have gone out before the simulator's reader matched ours
    // (the first trial after start-up): say it again until the trial's frames come.
    if (awaiting_first_features && features.matched() > 0) {
      servo::to_msg(status, msgs::Trace{}, ctl.trial_id(), now, status_msg);
      statuses.write(status_msg);
    }
    // No features within the freshness age: stop rather than keep the last velocity.
    if (acting && !image_clock) {
      missing.add();
      ctl.missed_deadline(cmd, status);
      servo::to_msg(cmd, last_trace, ++seq, robot.model_hash(), now, cmd_msg);
      commands.write(cmd_msg);
      servo::to_msg(status, last_trace, ctl.trial_id(), now, status_msg);
      statuses.write(status_msg);
      acting = false;
    }
  }
  node.publish_diagnostics();
  return 0;
}

}  // namespace

// tweezers-servo's main() (servo_main.cpp) and tweezers-container run this.
int servo::servo_component(int argc, char** argv, rt::ShutdownSignal& shutdown) {
  common::Cli cli("tweezers-servo",
                  "Resolved-rate visual servoing of the tweezers tip onto the grain "
                  "(vision/features + hand/joint_state -> hand/joint_command, servo/status).");
  // No shared memory by default: the launch files restart the servo on failure, and a
  // servo SIGKILLed inside one of Fast DDS's shared-memory locks would otherwise stall or
  // abort its peers, the bridge included (runtime/shared_memory.hpp).
  rt::add_node_options(cli, "servo", "config/services/servo.yaml", /*shared_memory=*/false);
  cli.flag("check",
           "load the configuration and the model, print the derived grip forces "
           "and task joints, and exit");
  cli.flag("json", "with --check: print as JSON");
  cli.epilog("exit codes: 0 ok, 1 bad configuration or model, 2 usage error");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  common::Logger log("servo");
  // An option value refused after parsing (--domain, --log-level) exits 1 here, not 2.
  return common::run_main(log, {.usage = 1}, [&]() -> int {
    rt::configure_logger(cli, log);
    return run(cli, log, shutdown);
  });
}
