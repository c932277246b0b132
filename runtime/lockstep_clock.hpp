#pragma once
// The lockstep protocol, written once for the three nodes that take part in it (DESIGN.md
// section 5, docs/design/image-clock-and-lockstep.md). Plain data and a caller-given
// clock: the nodes feed it what arrives and the time, tests feed it numbers.
//
// The driver (the sim) uses one side:
//  - the image clock: frame k is exposed exactly one frame period after frame k-1, across
//    trials, whatever the pipeline's pace (expose);
//  - the start handshake: a trial's frames start once its peer (the servo) said it reset
//    for that trial (start_trial, peer_ready);
//  - the gate: frame k+1 goes out only once the command derived from frame k arrived, or
//    after a timeout (frame_sent, command_arrived, poll); an unanswered first frame of a
//    trial is sent again, up to Config::first_frame_repeats times, later ones count a miss
//    (timed_out). Frame numbers grow across trials, so a late command never matches.
// The followers (the tracker, the servo) use the other:
//  - a frame's trial is the one it carries, or the one system/trial named (follow);
//  - a frame already answered (the driver's repeat) is answered again, not measured
//    again (is_repeat, answered);
//  - time is the frame's exposure, and the joint state that goes with a frame is the one
//    stamped with it, which the driver publishes before the frame (state_matches).
#include <cstdint>

namespace tweezers::runtime {

class LockstepClock {
 public:
  struct Config {
    std::uint64_t timeout_ns = 50'000'000;  // a frame's wait for its command
    int first_frame_repeats = 3;            // an unanswered frame 0 sent again, at most
  };
  enum class State { kIdle, kWaiting, kAnswered, kTimedOut };
  // What an unanswered frame leads to (timed_out).
  enum class Timeout { kRepeatFrame, kMiss };

  // How long a follower waits for a frame's joint state before answering without it.
  static constexpr std::uint64_t kStateWaitNs = 500'000'000;

  LockstepClock() noexcept = default;
  // image_base_ns: the exposure of the run's first frame.
  explicit LockstepClock(Config config, std::uint64_t image_base_ns = 0) noexcept
      : config_(config), image_base_ns_(image_base_ns) {}

  // ---- the driver: image clock
  // The next frame's exposure; the clock then stands one period_ns later.
  std::uint64_t expose(std::uint64_t period_ns) noexcept;
  // The last frame's exposure (a repeated frame and its joint state keep it).
  std::uint64_t last_exposure_ns() const noexcept { return last_exposure_ns_; }

  // ---- the driver: a trial's start
  // Trial trial_id waits for its peer: the current wait is dropped (the counters kept) and
  // the first frame may be repeated again.
  void start_trial(std::uint64_t trial_id) noexcept;
  // A peer's status naming status_trial_id: true when it is the trial waiting to start.
  bool peer_ready(std::uint64_t status_trial_id) const noexcept {
    return status_trial_id == trial_id_;
  }
  std::uint64_t trial_id() const noexcept { return trial_id_; }

  // ---- the driver: the gate
  // Frame seq went out at now_ns; from now on the clock waits for its command.
  void frame_sent(std::uint64_t seq, std::uint64_t now_ns) noexcept;
  // A command derived from frame_seq arrived: true when it answers the frame waited for
  // (apply it); false for a stale or early one (counted, dropped).
  bool command_arrived(std::uint64_t frame_seq) noexcept;
  // Where the wait stands at now_ns. kTimedOut is reported once per frame and counted.
  State poll(std::uint64_t now_ns) noexcept;
  // After poll said kTimedOut for the trial's frame frame_index: frame 0 is sent again
  // (the world has not moved, so the trial still repeats) up to the configured times,
  // since only a link of the pipeline still matching leaves it unanswered; any other
  // frame is a miss and the world moves on with the previous command.
  Timeout timed_out(std::uint64_t frame_index) noexcept;
  // Nanoseconds left before the timeout (0 when not waiting or past it).
  std::uint64_t remaining_ns(std::uint64_t now_ns) const noexcept;
  // Drops the current wait (a trial ended); keeps the counters.
  void reset() noexcept { state_ = State::kIdle; }

  State state() const noexcept { return state_; }
  std::uint64_t awaited_seq() const noexcept { return seq_; }
  std::uint64_t misses() const noexcept { return misses_; }
  std::uint64_t stale() const noexcept { return stale_; }
  std::uint64_t answered_commands() const noexcept { return answered_; }

  // ---- the followers
  // The trial the next frame belongs to. True when it changed to a trial (not 0, a
  // camera's frames): the follower resets, so a trial's output depends on its frames only.
  bool follow(std::uint64_t trial_id) noexcept;
  // Following a trial: true when frame seq is the last frame answered (the driver's repeat).
  bool is_repeat(std::uint64_t seq) const noexcept {
    return followed_ != 0 && seq == last_answered_;
  }
  void answered(std::uint64_t seq) noexcept { last_answered_ = seq; }
  bool following_a_trial() const noexcept { return followed_ != 0; }
  // The joint state stamped state_stamp_ns goes with (or after) the frame exposed at
  // exposure_ns.
  static bool state_matches(std::uint64_t state_stamp_ns, std::uint64_t exposure_ns) noexcept {
    return state_stamp_ns >= exposure_ns;
  }

 private:
  Config config_;
  std::uint64_t image_base_ns_ = 0;
  std::uint64_t image_time_ns_ = 0;
  std::uint64_t last_exposure_ns_ = 0;
  std::uint64_t trial_id_ = 0;
  int first_frame_repeats_ = 0;
  State state_ = State::kIdle;
  std::uint64_t seq_ = 0;
  std::uint64_t sent_ns_ = 0;
  std::uint64_t misses_ = 0;
  std::uint64_t stale_ = 0;
  std::uint64_t answered_ = 0;
  std::uint64_t followed_ = 0;
  std::uint64_t last_answered_ = 0;
};

}  // namespace tweezers::runtime
