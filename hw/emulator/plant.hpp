#pragma once
// The emulated actuator controller's joints: each integrates its commanded velocity (or
// moves toward its position target) at no more than its velocity limit and stops at its
// position limits, as a servo amplifier with ideal tracking would. No dynamics: effort
// reads 0. The tweezers' tip gap follows model::TweezersSpring for the squeeze applied.
#include <array>
#include <cstdint>
#include <vector>

#include "hw/protocol/codec.hpp"
#include "model/tweezers_spring.hpp"

namespace tweezers::hw::emulator {

struct PlantJoint {
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;  // > 0
};

struct PlantConfig {
  std::vector<PlantJoint> joints;  // actuated order, 1..16
  std::uint32_t model_hash = 0;
  std::uint64_t command_timeout_ns = 20'000'000;  // the controller's own watchdog
  double grip_speed = 0.15;                       // tip gap change rate [m/s]
};

class Plant {
 public:
  // Throws std::invalid_argument on a bad joint table; starts at q = 0 clamped into range.
  Plant(PlantConfig config, model::TweezersSpring spring);

  // Applies a decoded command at now_ns after integrating up to it. False when the
  // command is not for this joint order (count or model_hash differ): ignored.
  bool apply(const protocol::CommandDatagram& cmd, std::uint64_t now_ns) noexcept;
  // Integrates up to now_ns (substeps of at most 1 ms); runs the watchdog.
  void advance(std::uint64_t now_ns) noexcept;
  // The state now, answering cmd (echo fields); seq and stamp are the caller's to set.
  void fill_state(protocol::StateDatagram& out) const noexcept;

  std::uint8_t status() const noexcept;
  protocol::ControlMode mode() const noexcept {
    return holding() ? protocol::ControlMode::kHold : cmd_.mode;
  }
  double q(std::size_t i) const noexcept { return q_[i]; }

 private:
  bool holding() const noexcept;
  void step(double dt) noexcept;

  PlantConfig config_;
  model::TweezersSpring spring_;
  std::uint8_t count_ = 0;
  std::array<double, protocol::kMaxJoints> q_{};
  std::array<double, protocol::kMaxJoints> qdot_{};
  protocol::CommandDatagram cmd_;
  bool have_cmd_ = false;
  bool watchdog_ = true;
  bool at_limit_ = false;
  std::uint64_t last_ns_ = 0;
  std::uint64_t last_cmd_ns_ = 0;
  double gap_ = 0.0;
};

}  // namespace tweezers::hw::emulator
