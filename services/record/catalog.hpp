#pragma once
// The topics the recorder, replay and tweezers-topic know: each topic's IDL type, its
// QoS role, and how a sample's own stamps become an MCAP message's times. Types are
// reached through with_type(kind, fn), which calls fn(std::type_identity<PubSubType>{}).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/role.hpp"

namespace tweezers::record {

enum class TopicKind {
  kFrame,
  kFeatures,
  kJointState,
  kJointCommand,
  kServoStatus,
  kGroundTruth,
  kDiagnostics,
  kTrial,
  kEStop
};

struct TopicInfo {
  TopicKind kind;
  const char* topic;      // "camera/frame"
  const char* type_name;  // "tweezers::msgs::Frame": the schema name and the DDS type name
  runtime::Role role;
};

const std::array<TopicInfo, 9>& all_topics() noexcept;
const TopicInfo* find_topic(std::string_view topic) noexcept;

template <class Fn>
decltype(auto) with_type(TopicKind kind, Fn&& fn) {
  switch (kind) {
    case TopicKind::kFrame:
      return fn(std::type_identity<msgs::FramePubSubType>{});
    case TopicKind::kFeatures:
      return fn(std::type_identity<msgs::FeaturesPubSubType>{});
    case TopicKind::kJointState:
      return fn(std::type_identity<msgs::JointStatePubSubType>{});
    case TopicKind::kJointCommand:
      return fn(std::type_identity<msgs::JointCommandPubSubType>{});
    case TopicKind::kServoStatus:
      return fn(std::type_identity<msgs::ServoStatusPubSubType>{});
    case TopicKind::kGroundTruth:
      return fn(std::type_identity<msgs::GroundTruthPubSubType>{});
    case TopicKind::kDiagnostics:
      return fn(std::type_identity<msgs::DiagnosticsPubSubType>{});
    case TopicKind::kTrial:
      return fn(std::type_identity<msgs::TrialControlPubSubType>{});
    case TopicKind::kEStop:
      break;
  }
  return fn(std::type_identity<msgs::EStopPubSubType>{});
}

// An MCAP message's times and sequence, from the sample's own stamps: log time and
// publish time are both the instant the topic's writer stamped the sample (a Trace's
// hop field, or stamp_ns), so the recorder's own scheduling does not move them. 0 when
// the sample carries no such stamp (GroundTruth) or left it unset: the recorder then
// uses the time it took the sample.
struct Stamps {
  std::uint64_t time_ns = 0;
  std::uint64_t sequence = 0;
  bool has_sequence = false;
};
Stamps stamps_of(const msgs::Frame& m) noexcept;
Stamps stamps_of(const msgs::Features& m) noexcept;
Stamps stamps_of(const msgs::JointState& m) noexcept;
Stamps stamps_of(const msgs::JointCommand& m) noexcept;
Stamps stamps_of(const msgs::ServoStatus& m) noexcept;
Stamps stamps_of(const msgs::GroundTruth& m) noexcept;
Stamps stamps_of(const msgs::Diagnostics& m) noexcept;
Stamps stamps_of(const msgs::TrialControl& m) noexcept;
Stamps stamps_of(const msgs::EStop& m) noexcept;

// The project's IDL, as the schema data of every channel.
const char* idl_text() noexcept;

}  // namespace tweezers::record
