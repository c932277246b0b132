#include "services/record/lockstep_queue.hpp"

#include <cstring>
#include <utility>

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
  const auto ordered = [](const Pending& p) {
    return p.kind == TopicKind::kFrame || p.kind == TopicKind::kJointState;
  };
  if (!ordered(q_.front())) return take(0);
  // Among the frames and joint states before the next other message, the one with the
  // smallest (stamp, joint state first); it goes once something later has been read.
  const auto key = [](const Pending& p) {
    return std::make_pair(p.stamp_ns, p.kind == TopicKind::kFrame ? 1 : 0);
  };
  std::size_t first = 0;
  bool covered = false;
  for (std::size_t i = 1; i < q_.size() && ordered(q_[i]); ++i) {
    if (key(q_[i]) < key(q_[first])) {
      first = i;
      covered = true;  // the one it displaces is later
    } else if (key(q_[first]) < key(q_[i])) {
      covered = true;
    }
  }
  if (covered || finished_ || q_.size() > window_) return take(first);
  return std::nullopt;
}

}  // namespace tweezers::record
