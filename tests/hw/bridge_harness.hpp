#pragma once
// The bridge's DDS-free core (supervisor + controller link) driven in real time at the
// configured control rate against a real UDP peer, as the node drives it.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/clock.hpp"
#include "hw/bridge/bridge_config.hpp"
#include "hw/link/controller_link.hpp"
#include "tests/hw/emulator_process.hpp"

namespace tweezers::hw::testing {

inline bridge::BridgeConfig bridge_config() {
  return bridge::BridgeConfig::load(env_or_throw("TWEEZERS_SOURCE_DIR") +
                                    "/config/services/hw_bridge.yaml");
}

class BridgeHarness {
 public:
  explicit BridgeHarness(std::uint16_t controller_port,
                         const std::function<void(safety::SafetyConfig&)>& tweak = {})
      : config_(bridge_config()) {
    if (tweak) tweak(config_.safety);
    supervisor_ =
        std::make_unique<safety::Supervisor>(bridge::make_limits(config_), config_.safety);
    link_ = std::make_unique<link::ControllerLink>(
        *supervisor_, link::UdpSocket::bind("127.0.0.1", 0),
        link::Endpoint::resolve("127.0.0.1", controller_port));
  }

  // Runs control periods for duration_ms of real time; before each send, per_tick(now),
  // after it, after(now). pump (optional) runs first in each period, for a proxy between
  // bridge and emulator.
  void run(double duration_ms, const std::function<void(std::uint64_t)>& per_tick = {},
           const std::function<void(std::uint64_t)>& after = {},
           const std::function<void()>& pump = {}) {
    const std::uint64_t period = config_.safety.period_ns;
    const std::uint64_t start = common::monotonic_ns();
    const std::uint64_t end = start + static_cast<std::uint64_t>(duration_ms * 1e6);
    for (std::uint64_t next = start; next < end; next += period) {
      common::sleep_until_ns(next);
      if (pump) pump();
      const std::uint64_t now = common::monotonic_ns();
      link_->receive(now);
      if (per_tick) per_tick(now);
      link_->send(now);
      if (after) after(now);
      ++ticks_;
    }
  }

  // A velocity command on one joint, stamped now (or stamp), with the next seq.
  safety::CommandInput velocity(std::size_t joint, double v, std::uint64_t now) {
    safety::CommandInput c;
    c.seq = ++seq_;
    c.stamp_ns = now;
    c.model_hash = supervisor_->limits().model_hash;
    c.count = static_cast<std::uint32_t>(supervisor_->limits().joints.size());
    c.mode = 1;
    c.qdot_d[joint] = v;
    c.grip_force = 0.5;
    return c;
  }

  safety::Supervisor& sup() { return *supervisor_; }
  link::ControllerLink& link() { return *link_; }
  const bridge::BridgeConfig& config() const { return config_; }
  std::uint64_t ticks() const { return ticks_; }
  std::uint16_t local_port() const { return link_->socket().local_port(); }

 private:
  bridge::BridgeConfig config_;
  std::unique_ptr<safety::Supervisor> supervisor_;
  std::unique_ptr<link::ControllerLink> link_;
  std::uint64_t seq_ = 0;
  std::uint64_t ticks_ = 0;
};

}  // namespace tweezers::hw::testing
