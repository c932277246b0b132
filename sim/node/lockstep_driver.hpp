#pragma once
// Lockstep: frame k+1 is rendered only once the command derived from frame k has arrived,
// or the lockstep timeout passed (a miss, the previous command held); the protocol itself
// is runtime::LockstepClock's. A command is answered in the thread that delivers it (the
// next frame rendered and sent right there, a context switch less per frame than waking
// the host's thread); the host's thread starts trials and keeps the timeout.
#include <cstdint>
#include <mutex>

#include "msgs/tweezersPubSubTypes.h"
#include "runtime/lifecycle.hpp"
#include "runtime/lockstep_clock.hpp"
#include "sim/node/sim_cell.hpp"

namespace tweezers::sim {

class LockstepDriver final : public SimDriver {
 public:
  // How long the host's thread sleeps with no trial running (and at most while one runs).
  static constexpr std::uint64_t kIdleLookNs = 50'000'000;

  LockstepDriver(SimCell& cell, runtime::LockstepClock& clock, runtime::LifecycleHost& host,
                 const TickPublisher& out,
                 const runtime::Reader<msgs::JointCommandPubSubType>& commands)
      : cell_(cell), clock_(clock), host_(host), out_(out), commands_(commands) {}

  void start() override;
  void stop() override { pending_start_ = false; }
  void on_command(const msgs::JointCommand& c) override;
  std::uint64_t tick(runtime::StateLock& lock, std::uint64_t now_ns) override;

 private:
  void begin_trial(runtime::StateLock& lock);
  void wait_for_servo();
  void publish();
  void advance();
  void check_timeout();

  SimCell& cell_;
  runtime::LockstepClock& clock_;
  runtime::LifecycleHost& host_;
  const TickPublisher& out_;
  const runtime::Reader<msgs::JointCommandPubSubType>& commands_;
  bool pending_start_ = false;        // a trial started, waiting for the servo's reset
  bool publish_first_frame_ = false;  // a trial started, frame 0 not sent yet
};

}  // namespace tweezers::sim
