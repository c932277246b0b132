#include "runtime/lockstep_clock.hpp"

namespace tweezers::runtime {

std::uint64_t LockstepClock::expose(std::uint64_t period_ns) noexcept {
  last_exposure_ns_ = image_base_ns_ + image_time_ns_;
  image_time_ns_ += period_ns;
  return last_exposure_ns_;
}

void LockstepClock::start_trial(std::uint64_t trial_id) noexcept {
  trial_id_ = trial_id;
  first_frame_repeats_ = 0;
  reset();
}

void LockstepClock::frame_sent(std::uint64_t seq, std::uint64_t now_ns) noexcept {
  seq_ = seq;
  sent_ns_ = now_ns;
  state_ = State::kWaiting;
}

bool LockstepClock::command_arrived(std::uint64_t frame_seq) noexcept {
  if (state_ == State::kWaiting && frame_seq == seq_) {
    state_ = State::kAnswered;
    ++answered_;
    return true;
  }
  ++stale_;
  return false;
}

LockstepClock::State LockstepClock::poll(std::uint64_t now_ns) noexcept {
  if (state_ == State::kWaiting && now_ns - sent_ns_ >= config_.timeout_ns) {
    state_ = State::kTimedOut;
    ++misses_;
  }
  return state_;
}

LockstepClock::Timeout LockstepClock::timed_out(std::uint64_t frame_index) noexcept {
  if (frame_index == 0 && first_frame_repeats_ < config_.first_frame_repeats) {
    ++first_frame_repeats_;
    return Timeout::kRepeatFrame;
  }
  return Timeout::kMiss;
}

std::uint64_t LockstepClock::remaining_ns(std::uint64_t now_ns) const noexcept {
  if (state_ != State::kWaiting) return 0;
  const std::uint64_t elapsed = now_ns - sent_ns_;
  return elapsed >= config_.timeout_ns ? 0 : config_.timeout_ns - elapsed;
}

bool LockstepClock::follow(std::uint64_t trial_id) noexcept {
  if (trial_id == followed_) return false;
  followed_ = trial_id;
  last_answered_ = 0;
  return followed_ != 0;
}

}  // namespace tweezers::runtime
