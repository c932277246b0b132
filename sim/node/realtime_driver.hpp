#pragma once
// Real time: one loop for the node's life, as the cell's devices stream: joint states at
// ~1 kHz like the hardware bridge (hand/joint_state's deadline assumes it), a frame every
// k-th tick at the camera rate; trial frames while a trial runs, idle frames between
// trials (after the first), so every reader's deadline counts only real lateness. A
// command applies the moment it arrives, as the bridge forwards it: the world is stepped
// lazily up to the wall-clock instant of arrival, then takes the command.
#include <cstdint>
#include <mutex>

#include "msgs/tweezersPubSubTypes.h"
#include "sim/node/sim_cell.hpp"

namespace tweezers::sim {

// The tick clock for a camera rate: a whole number of joint-state ticks per frame, at
// about state_rate_hz.
struct TickClock {
  int ticks_per_frame = 1;
  double tick_s = 0.001;
  std::uint64_t tick_ns = 1'000'000;
};
TickClock tick_clock(double fps, double state_rate_hz) noexcept;

// Ticks lost when the loop woke at now_ns for a tick due at next_ns (the machine stalled
// it by more than a tick): they are skipped rather than published in a burst.
std::uint64_t ticks_to_skip(std::uint64_t now_ns, std::uint64_t next_ns,
                            std::uint64_t tick_ns) noexcept;

// A command answering a frame older than the one last applied, or written longer than
// max_age_ns ago, would move the hand toward where the grain was: under packet loss a
// reliable repair can arrive late, and a restarted servo may answer old frames.
bool stale_in_realtime(const msgs::JointCommand& c, const msgs::Trace& last_applied,
                       std::uint64_t max_age_ns, std::uint64_t now_ns) noexcept;

class RealtimeDriver final : public SimDriver {
 public:
  static constexpr double kStateRateHz = 1000.0;  // the bridge's rate (hw/PROTOCOL.md)

  RealtimeDriver(SimCell& cell, const TickBuilder& ticks, double fps);

  // Starts the clock now (the host's periodic loop ticks at the times tick() returns).
  void start_clock();
  void start() override;
  void stop() override { starting_ = false; }
  void on_command(const msgs::JointCommand& c) override;
  std::uint64_t tick(runtime::StateLock& lock, std::uint64_t now_ns) override;

 private:
  bool servo_ready_now();
  void hold_if_silent(std::uint64_t now_ns);
  std::optional<Tick> take_tick();

  SimCell& cell_;
  const TickBuilder& ticks_;
  double fps_;
  TickClock clock_;
  std::uint64_t next_ns_ = 0;
  std::uint64_t tick_ = 0;  // ticks of the joint-state clock since the trial's start
  std::uint64_t trial_start_ns_ = 0;
  bool starting_ = false;  // reset, waiting for the servo's reset status
  std::uint64_t start_deadline_ns_ = 0;
  bool command_live_ = false;  // a command applied within the deadline
  std::uint64_t command_rx_ns_ = 0;
};

}  // namespace tweezers::sim
