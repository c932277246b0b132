#pragma once
// What the sim node's parts share, all under the lifecycle host's state lock: the world
// and the hand command, the trial, the tick's builder and publisher, the servo's status,
// the counters. The drivers (lockstep_driver.hpp, realtime_driver.hpp) act on it.
#include <cstdint>

#include "common/log.hpp"
#include "model/robot_model.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/node.hpp"
#include "runtime/state_mutex.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/node/tick.hpp"
#include "sim/node/tick_publisher.hpp"
#include "sim/node/trial_sequencer.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

struct SimCounters {
  runtime::NamedCounter* rejected;
  runtime::NamedCounter* lockstep_misses;
  runtime::NamedCounter* stale;
  runtime::NamedCounter* deadline_holds;
  runtime::NamedCounter* ticks_skipped;
  runtime::NamedCounter* trials;
};

class SimCell {
 public:
  SimCell(const SimConfig& config, common::Logger& log, const model::RobotModel& robot,
          World& world, TrialSequencer& trials, TickBuilder& ticks, TickPublisher& out,
          runtime::Reader<msgs::ServoStatusPubSubType>& status, SimCounters counters);

  // The trial starts: the hand holds, no command applied yet. False when it cannot.
  bool start_trial(const msgs::TrialControl& t);
  // Converts and applies a command, which took effect at applied_ns (its trace says so);
  // false (counted) when it does not fit this robot.
  bool apply(const msgs::JointCommand& c, std::uint64_t applied_ns);
  // Holds the hand (zero velocity, the grip kept).
  void hold();
  // The servo said it gave up on this trial: the world's judge hears it.
  void watch_servo_status();
  // The trial is over: what it says logged, its last ground truth out.
  void finish_trial();
  // Lockstep (and trial ends): the world's frame now, taken and sent under the lock.
  std::uint64_t publish_frame(FrameKind kind = FrameKind::kTrial);
  Tick snapshot(FrameKind kind) { return ticks_.snapshot(kind, world, trials.trial()); }
  // Renders and writes t; needs no lock (the caller's thread alone changes the renderer).
  void send(const Tick& t);

  const SimConfig& config;
  common::Logger& log;
  World& world;
  TrialSequencer& trials;
  runtime::Reader<msgs::ServoStatusPubSubType>& status;
  SimCounters counters;
  bool running = false;

 private:
  const model::RobotModel& robot_;
  TickBuilder& ticks_;
  TickPublisher& out_;
  HandCommand hand_;
  bool servo_failed_ = false;
  std::uint64_t misses_at_start_ = 0;
};

// How the sim paces its camera: lockstep (each frame waits for its command) or real time.
class SimDriver {
 public:
  virtual ~SimDriver() = default;
  virtual void start() = 0;  // a trial started (the cell's start_trial succeeded)
  virtual void stop() = 0;   // system/trial stop, or a start that failed
  virtual void on_command(const msgs::JointCommand& c) = 0;  // under the lock
  // The host's thread, under the lock: see runtime::LifecycleNode::tick.
  virtual std::uint64_t tick(runtime::StateLock& lock, std::uint64_t now_ns) = 0;
};

}  // namespace tweezers::sim
