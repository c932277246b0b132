#pragma once
// Checks a received sample against the bounds its IDL promises. fastddsgen 2.3's
// deserializer does not enforce sequence bounds (bounded strings are fixed_string and
// cannot overflow), and fixed arrays carry a separate count,
// so a peer can send a sample that would index past what the receiver expects.
#include "msgs/tweezers.h"

namespace tweezers::runtime {

template <class T>
inline bool within_bounds(const T&) noexcept {
  return true;
}

template <>
inline bool within_bounds(const msgs::Frame& f) noexcept {
  return f.width() <= msgs::FRAME_MAX_WIDTH && f.height() <= msgs::FRAME_MAX_HEIGHT;
}
template <>
inline bool within_bounds(const msgs::JointState& s) noexcept {
  return s.count() <= msgs::MAX_JOINTS;
}
template <>
inline bool within_bounds(const msgs::JointCommand& c) noexcept {
  return c.count() <= msgs::MAX_JOINTS;
}
template <>
inline bool within_bounds(const msgs::Diagnostics& d) noexcept {
  return d.topics().size() <= 16 && d.counters().size() <= 32;
}

}  // namespace tweezers::runtime
