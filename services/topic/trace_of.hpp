#pragma once
// The Trace a sample carries, for tweezers-topic delay: its own (frames, features,
// commands, servo status) or, for a joint state, that of the last command applied.
#include "msgs/tweezers.h"

namespace tweezers::topic {

inline const msgs::Trace* trace_of(const msgs::Frame& m) {
  return &m.trace();
}
inline const msgs::Trace* trace_of(const msgs::Features& m) {
  return &m.trace();
}
inline const msgs::Trace* trace_of(const msgs::JointCommand& m) {
  return &m.trace();
}
inline const msgs::Trace* trace_of(const msgs::ServoStatus& m) {
  return &m.trace();
}
inline const msgs::Trace* trace_of(const msgs::JointState& m) {
  return &m.last_applied();
}
template <class T>
const msgs::Trace* trace_of(const T&) {
  return nullptr;
}

}  // namespace tweezers::topic
