#pragma once
// The lockstep protocol (DESIGN.md section 5): frame k+1 is rendered only once the
// command derived from frame k has arrived, or after a timeout that counts a miss and
// holds the previous command. Frame numbers grow across trials, so a late command from
// an earlier frame or trial never matches. Plain data and caller-given clock: the node
// feeds it arrivals and the time, tests feed it numbers.
#include <cstdint>

namespace tweezers::sim {

class LockstepGate {
 public:
  explicit LockstepGate(std::uint64_t timeout_ns) noexcept : timeout_ns_(timeout_ns) {}

  enum class State { kIdle, kWaiting, kAnswered, kTimedOut };

  // Frame seq went out at now_ns; from now on the gate waits for its command.
  void frame_sent(std::uint64_t seq, std::uint64_t now_ns) noexcept;
  // A command derived from frame_seq arrived. Returns true when it answers the frame
  // being waited for (apply it); false for a stale or early one (counted, dropped).
  bool command_arrived(std::uint64_t frame_seq) noexcept;
  // Where the wait stands at now_ns. kTimedOut is reported once per frame and counted.
  State poll(std::uint64_t now_ns) noexcept;
  // Nanoseconds left before the timeout (0 when not waiting or past it).
  std::uint64_t remaining_ns(std::uint64_t now_ns) const noexcept;
  // Drops the current wait (a trial ended); keeps the counters.
  void reset() noexcept { state_ = State::kIdle; }

  State state() const noexcept { return state_; }
  std::uint64_t awaited_seq() const noexcept { return seq_; }
  std::uint64_t misses() const noexcept { return misses_; }
  std::uint64_t stale() const noexcept { return stale_; }
  std::uint64_t answered() const noexcept { return answered_; }

 private:
  std::uint64_t timeout_ns_;
  State state_ = State::kIdle;
  std::uint64_t seq_ = 0;
  std::uint64_t sent_ns_ = 0;
  std::uint64_t misses_ = 0;
  std::uint64_t stale_ = 0;
  std::uint64_t answered_ = 0;
};

}  // namespace tweezers::sim
