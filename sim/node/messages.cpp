#include "sim/node/messages.hpp"

#include <cmath>
#include <cstddef>

namespace tweezers::sim {

msgs::TrialOutcome to_msg(Outcome o) noexcept {
  switch (o) {
    case Outcome::kRunning:
      return msgs::OUTCOME_RUNNING;
    case Outcome::kGrasped:
      return msgs::OUTCOME_GRASPED;
    case Outcome::kFlipped:
      return msgs::OUTCOME_FLIPPED;
    case Outcome::kMissed:
      return msgs::OUTCOME_MISSED;
    case Outcome::kDropped:
      return msgs::OUTCOME_DROPPED;
    case Outcome::kTimeout:
      return msgs::OUTCOME_TIMEOUT;
    case Outcome::kLost:
      return msgs::OUTCOME_LOST;
  }
  return msgs::OUTCOME_RUNNING;
}

msgs::ContactState to_msg(model::ContactState c) noexcept {
  switch (c) {
    case model::ContactState::kSoftFinger:
      return msgs::CONTACT_SOFT_FINGER;
    case model::ContactState::kPoint:
      return msgs::CONTACT_POINT;
    case model::ContactState::kSliding:
      return msgs::CONTACT_SLIDING;
  }
  return msgs::CONTACT_SLIDING;
}

msgs::Vec3 to_msg(const Eigen::Vector3d& v) noexcept {
  msgs::Vec3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

bool to_hand_command(const msgs::JointCommand& c, const model::RobotModel& robot,
                     HandCommand& hand) noexcept {
  const int n = robot.num_actuated();
  if (c.model_hash() != robot.model_hash() || c.count() != n) return false;
  for (int i = 0; i < n; ++i) {
    const double qd = c.qdot_d()[static_cast<std::size_t>(i)];
    const double pd = c.q_d()[static_cast<std::size_t>(i)];
    if (!std::isfinite(qd) || !std::isfinite(pd)) return false;
    hand.qdot_d[i] = qd;
    hand.q_d[i] = pd;
  }
  if (!std::isfinite(c.grip_force()) || c.grip_force() < 0.0 || c.mode() > msgs::COMMAND_POSITION) {
    return false;
  }
  hand.mode = c.mode() == msgs::COMMAND_VELOCITY   ? CommandMode::kVelocity
              : c.mode() == msgs::COMMAND_POSITION ? CommandMode::kPosition
                                                   : CommandMode::kHold;
  hand.grip_force = c.grip_force();
  hand.close = c.close();
  return true;
}

void fill_joint_state(const World& world, const model::RobotModel& robot,
                      msgs::JointState& s) noexcept {
  s.model_hash(robot.model_hash());
  const int n = robot.num_actuated();
  s.count(static_cast<std::uint16_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    s.q()[k] = world.q()[i];
    s.qdot()[k] = world.qdot()[i];
    s.effort()[k] = world.effort()[i];
  }
  const Truth& t = world.truth();
  s.grip_opening(t.tip_gap);
  s.grip_force(t.squeeze);
  s.passive_angle(world.passive().grip_angle);
}

void fill_ground_truth(const Truth& t, std::uint64_t trial_id, std::uint64_t seed,
                       std::uint64_t frame_seq, std::optional<msgs::TrialOutcome> final_outcome,
                       msgs::GroundTruth& g) noexcept {
  g.trial_id(trial_id);
  g.seed(seed);
  g.step(t.step);
  g.frame_seq(frame_seq);
  g.sim_time(t.t);
  g.target_pos(to_msg(t.target_pos));
  g.target_vel(to_msg(t.target_vel));
  g.tip_pos(to_msg(t.tip_pos));
  g.tip_vel(to_msg(t.tip_vel));
  g.target_visible(t.target_visible);
  g.target_u(t.target_uv.x());
  g.target_v(t.target_uv.y());
  g.tip_u(t.tip_uv.x());
  g.tip_v(t.tip_uv.y());
  g.passive_angle(t.passive_angle);
  g.passive_rate(t.passive_rate);
  g.contact(to_msg(t.contact));
  g.tip_on_table(t.tip_on_table);
  g.grip_force(t.squeeze);
  g.tip_gap(t.tip_gap);
  g.outcome(final_outcome ? *final_outcome : to_msg(t.outcome));
  g.first_visible_time(t.first_visible_time);
  g.outcome_time(final_outcome ? t.t : t.outcome_time);
}

}  // namespace tweezers::sim
