#include "sim/node/sim_node.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/clock.hpp"
#include "model/camera.hpp"
#include "model/tool_params.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/lifecycle.hpp"
#include "runtime/lockstep_clock.hpp"
#include "sim/node/lockstep_driver.hpp"
#include "sim/node/realtime_driver.hpp"
#include "sim/node/sim_cell.hpp"
#include "sim/node/tick.hpp"
#include "sim/node/tick_publisher.hpp"
#include "sim/node/trial_sequencer.hpp"

namespace tweezers::sim {
namespace {

namespace rt = runtime;

// The world behind the real cell's topics, bound to the lifecycle host. Commands are
// applied in the thread that delivers them; the host's thread hears system/trial and runs
// the driver's clock (lockstep_driver.hpp, realtime_driver.hpp). The host's lock guards
// the world, the hand command and the trial state; a thread holding it never calls into
// the command reader.
class SimNode final : public rt::LifecycleNode {
 public:
  SimNode(const SimConfig& config, const model::RobotModel& robot, World& world,
          const rt::NodeOptions& options, common::Logger& log)
      : config_(config),
        log_(log),
        robot_(robot),
        world_(world),
        // Real time runs at the deployment's camera rate, the one every node's deadlines
        // come from (the paper's 500 fps when none is given).
        realtime_fps_(options.deadlines.camera_rate_hz > 0.0 ? options.deadlines.camera_rate_hz
                                                             : 500.0),
        clock_({.timeout_ns = config.lockstep_timeout_ns}, common::monotonic_ns()),
        trials_(config, world, realtime_fps_, log),
        ticks_(robot, clock_, config.lockstep) {}

  void configure(rt::Node& node) override {
    node_ = &node;
    out_.emplace(node);
    commands_.emplace(node.make_reader<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                     rt::Role::kCommand));
    status_.emplace(
        node.make_reader<msgs::ServoStatusPubSubType>(rt::topics::kServoStatus, rt::Role::kStatus));
    const SimCounters counters{
        &node.counter("sim.commands_rejected"),      &node.counter("sim.lockstep_misses"),
        &node.counter("sim.commands_stale"),         &node.counter("sim.deadline_holds"),
        &node.counter("sim.realtime_ticks_skipped"), &node.counter("sim.trials")};
    cell_.emplace(config_, log_, robot_, world_, trials_, ticks_, *out_, *status_, counters);
  }

  void activate(rt::LifecycleHost& host) override {
    node_->start_diagnostics();
    log_.info("ready: %s mode, %d actuated joints, scenarios in %s",
              config_.lockstep ? "lockstep" : "realtime", robot_.num_actuated(),
              config_.scenario_dir.c_str());
    RealtimeDriver* realtime = nullptr;
    if (config_.lockstep) {
      driver_ = std::make_unique<LockstepDriver>(*cell_, clock_, host, *out_, *commands_);
    } else {
      auto d = std::make_unique<RealtimeDriver>(*cell_, ticks_, realtime_fps_);
      realtime = d.get();
      driver_ = std::move(d);
    }
    host.answer<rt::Take::kEach>(*commands_,
                                 [this](const msgs::JointCommand& c) { driver_->on_command(c); });
    if (realtime != nullptr) realtime->start_clock();
  }

  void reset(const msgs::TrialControl& t) override {
    if (t.command() == msgs::TRIAL_STOP) {
      if (cell_->running) {
        log_.info("trial %llu stopped", static_cast<unsigned long long>(trials_.trial().id));
      }
      cell_->running = false;
      driver_->stop();
      return;
    }
    if (!cell_->start_trial(t)) {
      driver_->stop();
      return;
    }
    driver_->start();
  }

  std::uint64_t tick(runtime::StateLock& lock, std::uint64_t now_ns) override {
    return driver_->tick(lock, now_ns);
  }

  void deactivate() override { driver_.reset(); }

 private:
  const SimConfig& config_;
  common::Logger& log_;
  const model::RobotModel& robot_;
  World& world_;
  double realtime_fps_;
  rt::LockstepClock clock_;  // the driver's side: the image clock and the gate
  TrialSequencer trials_;
  TickBuilder ticks_;
  rt::Node* node_ = nullptr;
  std::optional<TickPublisher> out_;
  std::optional<rt::Reader<msgs::JointCommandPubSubType>> commands_;
  std::optional<rt::Reader<msgs::ServoStatusPubSubType>> status_;
  std::optional<SimCell> cell_;
  std::unique_ptr<SimDriver> driver_;
};

}  // namespace

int run_sim_node(const SimConfig& config, const runtime::NodeOptions& options, common::Logger& log,
                 runtime::ShutdownSignal& shutdown) {
  const auto robot = model::RobotModel::from_urdf_file(config.robot_urdf);
  const auto camera = model::Camera::from_yaml_file(config.camera_yaml);
  const auto grip = model::grip_model_from_yaml_file(config.tweezers_yaml);
  World world(robot, camera, grip, config.world);
  const int n = robot.num_actuated();
  if (n > static_cast<int>(msgs::MAX_JOINTS)) {
    throw std::runtime_error("the robot has " + std::to_string(n) +
                             " actuated joints; messages carry at most 16");
  }
  rt::LifecycleOptions lifecycle;
  lifecycle.trials_before_samples = false;
  if (config.lockstep) {
    lifecycle.first_wait = std::chrono::nanoseconds(LockstepDriver::kIdleLookNs);
  } else {
    lifecycle.pace = rt::LifecycleOptions::Pace::kPeriodic;
  }
  rt::LifecycleHost host(options, log, shutdown, lifecycle);
  SimNode sim(config, robot, world, options, log);
  return host.run(sim);
}

}  // namespace tweezers::sim
