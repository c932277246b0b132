#include "services/servo/messages.hpp"

#include <algorithm>

namespace tweezers::servo {

namespace {
ImagePoint point(const msgs::ImagePoint& p) noexcept {
  return {p.valid(), p.u(), p.v(), p.du(), p.dv(), p.position_sd_px()};
}
msgs::Strategy to_msg(Strategy s) noexcept {
  switch (s) {
    case Strategy::kPlane:
      return msgs::STRATEGY_PLANE;
    case Strategy::kUpward:
      return msgs::STRATEGY_UPWARD;
    case Strategy::kDownward:
      return msgs::STRATEGY_DOWNWARD;
    case Strategy::kNone:
      break;
  }
  return msgs::STRATEGY_NONE;
}
msgs::ContactState to_msg(Contact c) noexcept {
  switch (c) {
    case Contact::kPoint:
      return msgs::CONTACT_POINT;
    case Contact::kSliding:
      return msgs::CONTACT_SLIDING;
    case Contact::kSoftFinger:
      break;
  }
  return msgs::CONTACT_SOFT_FINGER;
}
msgs::GraspState to_msg(GraspState g) noexcept {
  switch (g) {
    case GraspState::kApproach:
      return msgs::GRASP_APPROACH;
    case GraspState::kClose:
      return msgs::GRASP_CLOSE;
    case GraspState::kVerify:
      return msgs::GRASP_VERIFY;
    case GraspState::kDone:
      return msgs::GRASP_DONE;
    case GraspState::kFailed:
      return msgs::GRASP_FAILED;
    case GraspState::kWait:
      break;
  }
  return msgs::GRASP_WAIT;
}
}  // namespace

FeaturesIn from_msg(const msgs::Features& m) noexcept {
  FeaturesIn f;
  f.frame_seq = m.trace().frame_seq();
  f.exposure_ns = m.trace().exposure_ns();
  f.target = point(m.target());
  f.tip = point(m.tip());
  return f;
}

JointStateIn from_msg(const msgs::JointState& m) noexcept {
  JointStateIn s;
  s.seq = m.seq();
  s.stamp_ns = m.stamp_ns();
  s.count = std::min<int>(m.count(), kMaxJoints);
  for (std::size_t i = 0; i < static_cast<std::size_t>(s.count); ++i) {
    s.q[i] = m.q()[i];
    s.qdot[i] = m.qdot()[i];
  }
  s.grip_opening = m.grip_opening();
  s.passive_angle = m.passive_angle();
  return s;
}

void to_msg(const CommandOut& c, const msgs::Trace& trace, std::uint64_t seq,
            std::uint32_t model_hash, std::uint64_t now_ns, msgs::JointCommand& m) noexcept {
  m.trace(trace);
  m.trace().command_pub_ns(now_ns);
  m.seq(seq);
  m.model_hash(model_hash);
  m.count(static_cast<std::uint16_t>(c.count));
  m.mode(c.mode == CommandMode::kVelocity ? msgs::COMMAND_VELOCITY : msgs::COMMAND_HOLD);
  m.qdot_d() = c.qdot_d;
  m.q_d().fill(0.0);
  m.grip_force(c.grip_force);
  m.close(c.close);
}

void to_msg(const StatusOut& s, const msgs::Trace& trace, std::uint64_t trial_id,
            std::uint64_t now_ns, msgs::ServoStatus& m) {
  m.trace(trace);
  m.trial_id(trial_id);
  m.stamp_ns(now_ns);
  m.strategy(to_msg(s.strategy));
  m.phase(static_cast<std::uint16_t>(s.phase));
  m.contact(to_msg(s.contact));
  m.grasp(to_msg(s.grasp));
  m.error_u(s.error_u);
  m.error_v(s.error_v);
  m.gain(s.gain);
  m.damping(s.damping);
  m.min_singular_value(s.min_singular_value);
  m.grip_force(s.grip_force);
  m.stale_features(static_cast<std::uint32_t>(s.stale_features));
  m.saturated(static_cast<std::uint32_t>(s.saturated));
  m.reason(s.reason);
}

}  // namespace tweezers::servo
