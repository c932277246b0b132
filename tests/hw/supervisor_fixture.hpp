#pragma once
// The supervisor tests' fixture: three joints, a controller that answers, active at 1 s.
#include <cstdint>

#include "hw/safety/supervisor.hpp"

namespace tweezers::hw::safety::testing {

namespace s = tweezers::hw::safety;
namespace p = tweezers::hw::protocol;

constexpr std::uint64_t kMs = 1'000'000;
constexpr std::uint32_t kHash = 0xABCD1234;

inline s::Limits limits(double acceleration = 1e6) {
  s::Limits l;
  l.model_hash = kHash;
  l.grip_force_max = 5.0;
  for (const char* name : {"a", "b", "c"}) l.joints.push_back({name, -1.0, 1.0, 2.0, acceleration});
  return l;
}

inline s::SafetyConfig config() {
  s::SafetyConfig c;
  c.period_ns = kMs;
  c.max_command_age_ns = 50 * kMs;
  c.future_tolerance_ns = 5 * kMs;
  c.command_deadline_ns = 10 * kMs;
  c.reply_timeout_ns = 20 * kMs;
  c.retry_initial_ns = 10 * kMs;
  c.retry_max_ns = 160 * kMs;
  return c;
}

inline p::StateDatagram state(double q = 0.0) {
  p::StateDatagram st;
  st.count = 3;
  st.model_hash = kHash;
  st.q = {q, q, q};
  return st;
}

inline s::CommandInput velocity(std::uint64_t seq, std::uint64_t stamp, double v) {
  s::CommandInput c;
  c.seq = seq;
  c.stamp_ns = stamp;
  c.model_hash = kHash;
  c.count = 3;
  c.mode = 1;
  c.qdot_d = {v, v, v};
  c.grip_force = 1.0;
  return c;
}

// A supervisor that has seen a state and gone active at t = 1 s.
struct Fixture {
  explicit Fixture(s::Limits l = limits(), s::SafetyConfig c = config()) : sup(l, c) {
    sup.tick(t);
    sup.on_state(state(), t);
    sup.tick(t);
  }
  // Advances one period, keeping the controller alive.
  s::TickOutput step(double q = 0.0) {
    t += kMs;
    sup.on_state(state(q), t);
    return sup.tick(t);
  }
  std::uint64_t t = 1000 * kMs;
  s::Supervisor sup;
};

}  // namespace tweezers::hw::safety::testing
