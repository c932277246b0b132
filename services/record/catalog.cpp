#include "services/record/catalog.hpp"

#include "services/record/idl_text.hpp"

namespace tweezers::record {

namespace t = runtime::topics;
using runtime::Role;

const std::array<TopicInfo, 9>& all_topics() noexcept {
  static const std::array<TopicInfo, 9> kTopics = {{
      {TopicKind::kFrame, t::kFrame, "tweezers::msgs::Frame", Role::kFrames},
      {TopicKind::kFeatures, t::kFeatures, "tweezers::msgs::Features", Role::kFeatures},
      {TopicKind::kJointState, t::kJointState, "tweezers::msgs::JointState", Role::kState},
      {TopicKind::kJointCommand, t::kJointCommand, "tweezers::msgs::JointCommand", Role::kCommand},
      {TopicKind::kServoStatus, t::kServoStatus, "tweezers::msgs::ServoStatus", Role::kStatus},
      {TopicKind::kGroundTruth, t::kGroundTruth, "tweezers::msgs::GroundTruth", Role::kStatus},
      {TopicKind::kDiagnostics, t::kDiagnostics, "tweezers::msgs::Diagnostics", Role::kDiagnostics},
      {TopicKind::kTrial, t::kTrial, "tweezers::msgs::TrialControl", Role::kEvents},
      {TopicKind::kEStop, t::kEStop, "tweezers::msgs::EStop", Role::kEvents},
  }};
  return kTopics;
}

const TopicInfo* find_topic(std::string_view topic) noexcept {
  for (const TopicInfo& i : all_topics()) {
    if (topic == i.topic) return &i;
  }
  return nullptr;
}

Stamps stamps_of(const msgs::Frame& m) noexcept {
  return {m.trace().frame_pub_ns(), m.trace().frame_seq(), true};
}
Stamps stamps_of(const msgs::Features& m) noexcept {
  return {m.trace().features_pub_ns(), m.trace().frame_seq(), true};
}
Stamps stamps_of(const msgs::JointState& m) noexcept {
  return {m.stamp_ns(), m.seq(), true};
}
Stamps stamps_of(const msgs::JointCommand& m) noexcept {
  return {m.trace().command_pub_ns(), m.seq(), true};
}
Stamps stamps_of(const msgs::ServoStatus& m) noexcept {
  return {m.stamp_ns(), m.trace().frame_seq(), m.trace().frame_seq() != 0};
}
Stamps stamps_of(const msgs::GroundTruth& m) noexcept {
  return {0, m.step(), true};
}
Stamps stamps_of(const msgs::Diagnostics& m) noexcept {
  return {m.stamp_ns(), 0, false};
}
Stamps stamps_of(const msgs::TrialControl& m) noexcept {
  return {m.stamp_ns(), m.trial_id(), true};
}
Stamps stamps_of(const msgs::EStop& m) noexcept {
  return {m.stamp_ns(), m.seq(), true};
}

const char* idl_text() noexcept {
  return kIdlText;
}

}  // namespace tweezers::record
