#pragma once
// The bridge's last line of safety, on plain data and without I/O: it validates each
// command from the network, decides once per control period what goes to the
// controller, and tracks the controller's liveness. Lifecycle as in ros2_control:
//
//   unconfigured --first valid state--> configured (reads state, sends hold)
//   configured --activate() or auto_activate--> active (forwards clamped commands)
//   any --no valid state for reply_timeout--> fault (holds; probes with backoff)
//   fault --valid state--> configured
//
// Every decision is counted (events.hpp). Nothing here allocates after construction and
// the per-message/per-tick calls are noexcept.
#include <array>
#include <cstdint>

#include "hw/protocol/codec.hpp"
#include "hw/safety/events.hpp"
#include "hw/safety/limits.hpp"

namespace tweezers::hw::safety {

struct SafetyConfig {
  std::uint64_t period_ns = 1'000'000;             // control period
  std::uint64_t max_command_age_ns = 50'000'000;   // older stamps are ignored
  std::uint64_t future_tolerance_ns = 5'000'000;   // stamps this far ahead are ignored
  std::uint64_t command_deadline_ns = 10'000'000;  // no command for this long -> hold
  std::uint64_t reply_timeout_ns = 20'000'000;     // no state for this long -> fault
  std::uint64_t retry_initial_ns = 10'000'000;     // first probe interval in fault
  std::uint64_t retry_max_ns = 500'000'000;        // probe interval cap (doubling)
  double velocity_reject_factor = 2.0;  // |qdot_d| above factor * limit is rejected, not clamped
  double position_reject_margin = 0.1;  // q_d beyond a limit by more than this is rejected
  bool auto_activate = true;            // configured -> active without an explicit activate()
};

// Throws std::invalid_argument naming the field when a value is out of its domain.
void validate(const SafetyConfig& config);

enum class Lifecycle : std::uint8_t { kUnconfigured, kConfigured, kActive, kFault };
const char* to_string(Lifecycle l) noexcept;

// A joint command as it comes off the network (hand/joint_command), not yet trusted.
struct CommandInput {
  std::uint64_t incarnation = 0;  // the writer's start-up draw; seq orders within it only
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;  // command_pub_ns of its trace
  std::uint32_t model_hash = 0;
  std::uint32_t count = 0;
  int mode = 0;  // 0 hold, 1 velocity, 2 position (msgs::CommandMode order)
  std::array<double, protocol::kMaxJoints> q_d{};
  std::array<double, protocol::kMaxJoints> qdot_d{};
  double grip_force = 0.0;
  bool close = false;
};

struct TickOutput {
  bool send = false;              // false between probes while the controller is silent
  protocol::CommandDatagram cmd;  // seq and stamp are the link's to fill
  std::uint64_t source_seq = 0;   // seq of the command forwarded, 0 when holding
};

class Supervisor {
 public:
  // Throws std::invalid_argument (via validate) on bad limits or config.
  Supervisor(Limits limits, SafetyConfig config);

  // A command from the network at local time now_ns. Returns the event it was counted
  // as: kAccepted, or why it was rejected or ignored. Ordering (hw/PROTOCOL.md, "Command
  // order"): seq must grow within an incarnation; a new incarnation is adopted from its
  // first valid, fresh command, after one hold period; and while the bridge holds for
  // want of a command, a fresh command stamped after the last accepted one re-anchors the
  // sequence, so no single sample (seq 2^64-1 included) shuts the writer out for longer
  // than the command deadline.
  Event submit(const CommandInput& cmd, std::uint64_t now_ns) noexcept;
  // A decoded, in-order state from the controller. False (and counted) when its joint
  // count or model hash is not ours.
  bool on_state(const protocol::StateDatagram& state, std::uint64_t now_ns) noexcept;

  void engage_estop() noexcept;
  // Releases the latch; a fresh command is needed before anything moves. False when no
  // estop was latched.
  bool rearm() noexcept;
  bool activate() noexcept;    // configured -> active
  bool deactivate() noexcept;  // active -> configured

  // Once per control period: what to send now.
  TickOutput tick(std::uint64_t now_ns) noexcept;

  Lifecycle lifecycle() const noexcept { return life_; }
  bool estop_latched() const noexcept { return estop_; }
  bool holding() const noexcept { return holding_; }
  const Counters& counters() const noexcept { return counters_; }
  const Limits& limits() const noexcept { return limits_; }
  const SafetyConfig& config() const noexcept { return config_; }
  std::uint64_t probe_interval_ns() const noexcept { return backoff_ns_; }

 private:
  Event check(const CommandInput& cmd, std::uint64_t now_ns) const noexcept;
  Event order(const CommandInput& cmd) const noexcept;
  void hold(TickOutput& out) noexcept;
  void forward(TickOutput& out) noexcept;
  void enter_fault(std::uint64_t now_ns) noexcept;

  using Joints = std::array<double, protocol::kMaxJoints>;

  Limits limits_;
  SafetyConfig config_;
  std::uint8_t count_;
  double dt_;
  Counters counters_;

  Lifecycle life_ = Lifecycle::kUnconfigured;
  bool started_ = false;
  bool estop_ = false;
  bool holding_ = true;

  bool have_target_ = false;
  bool deadline_holding_ = false;
  bool any_seq_ = false;
  bool incarnation_hold_ = false;  // one hold period before a new incarnation's command
  std::uint64_t incarnation_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint64_t last_stamp_ns_ = 0;
  std::uint64_t target_rx_ns_ = 0;
  CommandInput target_;

  std::uint64_t last_reply_ns_ = 0;
  Joints q_meas_{};
  Joints v_prev_{};
  Joints q_ref_{};
  bool q_ref_valid_ = false;
  double grip_force_ = 0.0;
  bool close_ = false;

  std::uint64_t next_probe_ns_ = 0;
  std::uint64_t backoff_ns_ = 0;
};

}  // namespace tweezers::hw::safety
