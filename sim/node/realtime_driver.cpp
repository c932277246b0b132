#include "sim/node/realtime_driver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/clock.hpp"

namespace tweezers::sim {

using common::monotonic_ns;

TickClock tick_clock(double fps, double state_rate_hz) noexcept {
  TickClock c;
  c.ticks_per_frame = std::max(1, static_cast<int>(std::lround(state_rate_hz / fps)));
  c.tick_s = 1.0 / (fps * c.ticks_per_frame);
  c.tick_ns = static_cast<std::uint64_t>(std::llround(c.tick_s * 1e9));
  return c;
}

std::uint64_t ticks_to_skip(std::uint64_t now_ns, std::uint64_t next_ns,
                            std::uint64_t tick_ns) noexcept {
  return now_ns > next_ns + tick_ns ? (now_ns - next_ns) / tick_ns : 0;
}

bool stale_in_realtime(const msgs::JointCommand& c, const msgs::Trace& last_applied,
                       std::uint64_t max_age_ns, std::uint64_t now_ns) noexcept {
  if (c.trace().frame_seq() < last_applied.frame_seq()) return true;
  return c.trace().command_pub_ns() + max_age_ns < now_ns;
}

RealtimeDriver::RealtimeDriver(SimCell& cell, const TickBuilder& ticks, double fps)
    : cell_(cell), ticks_(ticks), fps_(fps), clock_(tick_clock(fps, kStateRateHz)) {}

void RealtimeDriver::start_clock() {
  cell_.log.info("real time: %.0f fps, joint state every %.2f ms", fps_, clock_.tick_s * 1e3);
  next_ns_ = monotonic_ns();
}

// The camera keeps streaming (idle frames) while the servo resets: see tick.
void RealtimeDriver::start() {
  command_live_ = false;
  starting_ = true;
  start_deadline_ns_ = monotonic_ns() + cell_.config.servo_ready_timeout_ns;
}

// Between a trial's start and its first frame: true once the servo has said it reset for
// this trial (or the wait timed out, which is logged).
bool RealtimeDriver::servo_ready_now() {
  msgs::ServoStatus s;
  while (cell_.status.take(s)) {
    if (s.trial_id() == cell_.trials.trial().id) return true;
  }
  if (monotonic_ns() < start_deadline_ns_) return false;
  cell_.log.warn("trial %llu: no servo/status for it within %.0f ms; starting anyway",
                 static_cast<unsigned long long>(cell_.trials.trial().id),
                 static_cast<double>(cell_.config.servo_ready_timeout_ns) / 1e6);
  return true;
}

std::uint64_t RealtimeDriver::tick(runtime::StateLock& lock, std::uint64_t) {
  if (starting_ && servo_ready_now()) {
    starting_ = false;
    cell_.running = true;
    tick_ = 0;
    trial_start_ns_ = monotonic_ns();
  }
  const std::optional<Tick> out = take_tick();
  // Before the lock goes: a command arriving while this tick is sent steps the world to
  // its arrival, up to the next tick (on_command), not just to this one.
  ++tick_;
  lock.unlock();
  // Rendered and written unlocked: this thread alone changes the renderer (a trial's
  // start) and the frame and exposure bookkeeping.
  if (out) cell_.send(*out);
  // Behind by more than a tick (the machine stalled us): skip the lost ticks rather than
  // publish a burst; the readers' deadlines count the gap.
  next_ns_ += clock_.tick_ns;
  const std::uint64_t skipped = ticks_to_skip(monotonic_ns(), next_ns_, clock_.tick_ns);
  next_ns_ += skipped * clock_.tick_ns;
  if (skipped > 0) {
    cell_.counters.ticks_skipped->add(skipped);
    lock.lock();
    if (cell_.running) tick_ += skipped;
  }
  return next_ns_;
}

// What this tick sends, under the lock: the trial's world stepped to the tick, or the
// idle camera between trials (once a renderer exists).
std::optional<Tick> RealtimeDriver::take_tick() {
  const bool frame_tick = tick_ % static_cast<std::uint64_t>(clock_.ticks_per_frame) == 0;
  if (cell_.running) {
    cell_.world.run_until(static_cast<double>(tick_) * clock_.tick_s);
    hold_if_silent(monotonic_ns());
    cell_.watch_servo_status();
    if (cell_.trials.over()) {
      // The trial's last tick still streams, as an idle one: a tick without a joint state
      // (and a frame) was a deadline miss at every boundary.
      cell_.finish_trial();
      return cell_.snapshot(frame_tick ? FrameKind::kIdle : FrameKind::kStateOnly);
    }
    return cell_.snapshot(frame_tick ? FrameKind::kTrial : FrameKind::kStateOnly);
  }
  if (cell_.trials.renderer() != nullptr) {
    return cell_.snapshot(frame_tick ? FrameKind::kIdle : FrameKind::kStateOnly);
  }
  return std::nullopt;
}

// A command applies the moment it arrives, as the bridge forwards it: the world is
// stepped to the arrival (at most to the next tick) and takes the command there. It is
// applied at `now`, what the bridge would stamp on forwarding it; the stepping is the
// simulation catching up, not a delay of the hand.
void RealtimeDriver::on_command(const msgs::JointCommand& c) {
  if (!cell_.running) return;
  const std::uint64_t now = monotonic_ns();
  if (stale_in_realtime(c, ticks_.last_applied(), cell_.config.realtime_command_max_age_ns, now)) {
    cell_.counters.stale->add();
    return;
  }
  const double at_s = static_cast<double>(now - trial_start_ns_) / 1e9;
  cell_.world.run_until(std::min(at_s, static_cast<double>(tick_) * clock_.tick_s));
  if (cell_.apply(c, now)) {
    command_live_ = true;
    command_rx_ns_ = now;
  }
}

// As the bridge: no command applied for the deadline holds the hand (the grip kept),
// instead of following the last velocity for ever when the servo dies.
void RealtimeDriver::hold_if_silent(std::uint64_t now_ns) {
  if (!command_live_ || now_ns - command_rx_ns_ <= cell_.config.realtime_command_deadline_ns) {
    return;
  }
  command_live_ = false;
  cell_.hold();
  cell_.counters.deadline_holds->add();
}

}  // namespace tweezers::sim
