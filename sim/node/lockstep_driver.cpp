#include "sim/node/lockstep_driver.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/clock.hpp"

namespace tweezers::sim {

using common::monotonic_ns;

// The host's thread waits for the servo, then starts the trial (begin_trial).
void LockstepDriver::start() {
  clock_.start_trial(cell_.trials.trial().id);
  publish_first_frame_ = false;
  pending_start_ = true;
  cell_.log.debug("trial %llu: %s seed %llu",
                  static_cast<unsigned long long>(cell_.trials.trial().id),
                  cell_.trials.scenario().name.c_str(),
                  static_cast<unsigned long long>(cell_.trials.trial().seed));
}

// Wakes for a trial message, else when the frame waited for would time out (at most every
// 50 ms, for shutdown): the frames' own pace is the command callback's.
std::uint64_t LockstepDriver::tick(runtime::StateLock& lock, std::uint64_t) {
  begin_trial(lock);
  if (cell_.running && publish_first_frame_) {
    publish_first_frame_ = false;
    publish();
  } else if (cell_.running) {
    check_timeout();
  }
  if (!cell_.running) return kIdleLookNs;
  return std::clamp<std::uint64_t>(clock_.remaining_ns(monotonic_ns()), 1'000'000, kIdleLookNs);
}

// A started trial runs once the servo has reset for it. The wait (up to
// servo_ready_timeout) runs without the state lock, so a command delivered meanwhile is
// not held up on it (it is counted stale: no trial runs yet). Trial messages that came
// during the wait are handled after it: a stop cancels the start, a newer start waits
// again. Frame 0 is stamped when it is sent, after the (variable) wait, so the first
// frames are not behind the grid (which would move it up at a load-dependent frame).
void LockstepDriver::begin_trial(runtime::StateLock& lock) {
  while (pending_start_ && !host_.shutdown().requested()) {
    const std::uint64_t waited_for = clock_.trial_id();
    lock.unlock();
    wait_for_servo();
    lock.lock();
    host_.take_trials();
    if (pending_start_ && clock_.trial_id() == waited_for) {
      pending_start_ = false;
      cell_.running = true;
      publish_first_frame_ = true;
    }
  }
}

// The servo resets on system/trial and says so on servo/status; frames before that would
// be judged by the previous trial's state machine. Also waits for the frame and command
// links: a frame nobody reads, or a command sent before its reader matched, would cost
// the first trial a lockstep miss.
void LockstepDriver::wait_for_servo() {
  const std::uint64_t end = monotonic_ns() + cell_.config.servo_ready_timeout_ns;
  const auto& shutdown = host_.shutdown();
  while (monotonic_ns() < end && !shutdown.requested() &&
         (out_.frame_readers() < 1 || commands_.matched() < 1)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  msgs::ServoStatus s;
  while (monotonic_ns() < end && !shutdown.requested()) {
    cell_.status.wait(std::chrono::milliseconds(5));
    while (cell_.status.take(s)) {
      if (clock_.peer_ready(s.trial_id())) return;
    }
  }
  cell_.log.warn("trial %llu: no servo/status for it within %.0f ms; starting anyway",
                 static_cast<unsigned long long>(clock_.trial_id()),
                 static_cast<double>(cell_.config.servo_ready_timeout_ns) / 1e6);
}

void LockstepDriver::on_command(const msgs::JointCommand& c) {
  // Outside a trial, or not answering the frame waited for: a late or early command.
  if (!cell_.running || !clock_.command_arrived(c.trace().frame_seq())) {
    cell_.counters.stale->add();
    return;
  }
  cell_.apply(c, monotonic_ns());
  advance();
}

void LockstepDriver::publish() {
  clock_.frame_sent(cell_.publish_frame(), monotonic_ns());
}

// The frame's command is in (or its wait timed out): the world moves one frame period and
// the next frame goes out, unless the trial is over.
void LockstepDriver::advance() {
  cell_.watch_servo_status();
  Trial& trial = cell_.trials.trial();
  ++trial.frame_index;
  cell_.world.run_until(cell_.trials.frame_time(trial.frame_index));
  if (cell_.trials.over()) {
    cell_.finish_trial();
    return;
  }
  publish();
}

void LockstepDriver::check_timeout() {
  if (clock_.poll(monotonic_ns()) != runtime::LockstepClock::State::kTimedOut) return;
  if (clock_.timed_out(cell_.trials.trial().frame_index) ==
      runtime::LockstepClock::Timeout::kRepeatFrame) {
    clock_.frame_sent(cell_.publish_frame(FrameKind::kRepeat), monotonic_ns());
    return;
  }
  cell_.counters.lockstep_misses->add();
  advance();
}

}  // namespace tweezers::sim
