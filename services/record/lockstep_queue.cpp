#include "services/record/lockstep_queue.hpp"

#include <cstring>

namespace tweezers::record {

namespace {

// The CDR body starts after the 4-byte encapsulation header; Trace is six uint64s.
std::uint64_t u64_at(const std::uint8_t* cdr, std::size_t n, std::size_t offset) noexcept {
  if (n < 4 + offset + 8) return 0;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= std::uint64_t{cdr[4 + offset + static_cast<std::size_t>(i)]} << (8 * i);
  return v;
}

}  // namespace

std::uint64_t frame_seq_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 0);  // Frame.trace.frame_seq
}

std::uint64_t trial_id_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 0);  // TrialControl.trial_id
}

std::uint64_t frame_exposure_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 8);  // Frame.trace.exposure_ns
}

std::uint64_t joint_state_stamp_of(const std::uint8_t* cdr, std::size_t n) noexcept {
  return u64_at(cdr, n, 6 * 8 + 8);  // after last_applied (a Trace) and seq
}

std::optional<Pending> LockstepQueue::take(std::size_t i) {
  Pending p = std::move(q_[i]);
  q_.erase(q_.begin() + static_cast<std::ptrdiff_t>(i));
  return p;
}

std::optional<Pending> LockstepQueue::pop() {
  if (q_.empty()) return std::nullopt;
  if (q_.front().kind != TopicKind::kFrame) return take(0);
  const std::uint64_t exposure = q_.front().stamp_ns;
  bool covered = false;  // a joint state stamped at or after the exposure has been read
  for (std::size_t i = 1; i < q_.size(); ++i) {
    if (q_[i].kind != TopicKind::kJointState) continue;
    if (q_[i].stamp_ns <= exposure) return take(i);  // belongs before the frame
    covered = true;
  }
  if (covered || finished_ || q_.size() > window_) return take(0);
  return std::nullopt;
}

}  // namespace tweezers::record
