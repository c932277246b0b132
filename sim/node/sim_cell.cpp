#include "sim/node/sim_cell.hpp"

#include "sim/node/messages.hpp"

namespace tweezers::sim {

SimCell::SimCell(const SimConfig& config_in, common::Logger& log_in, const model::RobotModel& robot,
                 World& world_in, TrialSequencer& trials_in, TickBuilder& ticks, TickPublisher& out,
                 runtime::Reader<msgs::ServoStatusPubSubType>& status_in, SimCounters counters_in)
    : config(config_in),
      log(log_in),
      world(world_in),
      trials(trials_in),
      status(status_in),
      counters(counters_in),
      robot_(robot),
      ticks_(ticks),
      out_(out) {
  const int n = robot_.num_actuated();
  hand_.qdot_d = Eigen::VectorXd::Zero(n);
  hand_.q_d = Eigen::VectorXd::Zero(n);
}

bool SimCell::start_trial(const msgs::TrialControl& t) {
  if (!trials.start(t, ticks_.frame_seq())) {
    running = false;
    return false;
  }
  servo_failed_ = false;
  hand_.mode = CommandMode::kHold;
  hand_.qdot_d.setZero();
  hand_.grip_force = config.world.initial_grip_force;
  hand_.close = false;
  world.set_command(hand_);
  ticks_.last_applied() = msgs::Trace{};
  counters.trials->add();
  misses_at_start_ = counters.lockstep_misses->get();
  running = false;
  return true;
}

bool SimCell::apply(const msgs::JointCommand& c, std::uint64_t applied_ns) {
  if (!to_hand_command(c, robot_, hand_)) {
    counters.rejected->add();
    return false;
  }
  world.set_command(hand_);
  msgs::Trace& applied = ticks_.last_applied();
  applied = c.trace();
  applied.applied_ns(applied_ns);
  return true;
}

void SimCell::hold() {
  hand_.mode = CommandMode::kHold;
  hand_.qdot_d.setZero();
  world.set_command(hand_);
}

void SimCell::watch_servo_status() {
  msgs::ServoStatus s;
  while (status.take(s)) {
    if (s.trial_id() == trials.trial().id && s.grasp() == msgs::GRASP_FAILED && !servo_failed_) {
      servo_failed_ = true;
      world.servo_gave_up();
    }
  }
}

void SimCell::finish_trial() {
  trials.log_end(counters.lockstep_misses->get() - misses_at_start_);
  out_.write_truth(ticks_.final_truth(world, trials.trial()));
  running = false;
}

std::uint64_t SimCell::publish_frame(FrameKind kind) {
  const Tick t = snapshot(kind);
  send(t);
  return t.seq;
}

void SimCell::send(const Tick& t) {
  out_.send(t, *trials.renderer(), static_cast<std::uint32_t>(trials.scenario().exposure_us));
}

}  // namespace tweezers::sim
