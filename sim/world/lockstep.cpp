#include "sim/world/lockstep.hpp"

namespace tweezers::sim {

void LockstepGate::frame_sent(std::uint64_t seq, std::uint64_t now_ns) noexcept {
  seq_ = seq;
  sent_ns_ = now_ns;
  state_ = State::kWaiting;
}

bool LockstepGate::command_arrived(std::uint64_t frame_seq) noexcept {
  if (state_ == State::kWaiting && frame_seq == seq_) {
    state_ = State::kAnswered;
    ++answered_;
    return true;
  }
  ++stale_;
  return false;
}

LockstepGate::State LockstepGate::poll(std::uint64_t now_ns) noexcept {
  if (state_ == State::kWaiting && now_ns - sent_ns_ >= timeout_ns_) {
    state_ = State::kTimedOut;
    ++misses_;
  }
  return state_;
}

std::uint64_t LockstepGate::remaining_ns(std::uint64_t now_ns) const noexcept {
  if (state_ != State::kWaiting) return 0;
  const std::uint64_t elapsed = now_ns - sent_ns_;
  return elapsed >= timeout_ns_ ? 0 : timeout_ns_ - elapsed;
}

}  // namespace tweezers::sim
