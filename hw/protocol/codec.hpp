#pragma once
// The one encoder/decoder of the bridge <-> controller datagrams (hw/PROTOCOL.md).
// Plain structs in, bytes out, and back; nothing allocates and nothing throws, so the
// bridge's control loop and the emulator call it on every datagram.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace tweezers::hw::protocol {

inline constexpr std::uint16_t kMagic = 0x5A54;  // bytes 54 5A, "TZ"
inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kMaxJoints = 16;
inline constexpr std::size_t kHeaderSize = 24;
inline constexpr std::size_t kCrcSize = 4;
inline constexpr std::size_t kCommandFixedSize = 44;  // + 16 per joint
inline constexpr std::size_t kStateFixedSize = 60;    // + 24 per joint
inline constexpr std::size_t kMaxDatagramSize = kStateFixedSize + 24 * kMaxJoints;

enum class MessageType : std::uint8_t { kCommand = 1, kState = 2 };
enum class ControlMode : std::uint8_t { kHold = 0, kVelocity = 1, kPosition = 2 };

// Command header flags.
inline constexpr std::uint8_t kFlagClose = 1U << 0;
inline constexpr std::uint8_t kFlagEstop = 1U << 1;
inline constexpr std::uint8_t kCommandFlagsMask = kFlagClose | kFlagEstop;
// State status bits.
inline constexpr std::uint8_t kStatusWatchdogHold = 1U << 0;
inline constexpr std::uint8_t kStatusEstop = 1U << 1;
inline constexpr std::uint8_t kStatusAtLimit = 1U << 2;
inline constexpr std::uint8_t kStatusMask = kStatusWatchdogHold | kStatusEstop | kStatusAtLimit;

struct CommandDatagram {
  std::uint32_t seq = 0;
  std::uint32_t model_hash = 0;
  std::uint64_t stamp_ns = 0;
  std::uint8_t flags = 0;
  std::uint8_t count = 0;
  ControlMode mode = ControlMode::kHold;
  double grip_force = 0.0;
  std::array<double, kMaxJoints> q_d{};
  std::array<double, kMaxJoints> qdot_d{};
};

struct StateDatagram {
  std::uint32_t seq = 0;
  std::uint32_t model_hash = 0;
  std::uint64_t stamp_ns = 0;
  std::uint8_t count = 0;
  ControlMode mode = ControlMode::kHold;
  std::uint8_t status = 0;
  std::uint32_t echo_seq = 0;
  std::uint64_t echo_stamp_ns = 0;
  double grip_opening = 0.0;
  double grip_force = 0.0;
  std::array<double, kMaxJoints> q{};
  std::array<double, kMaxJoints> qdot{};
  std::array<double, kMaxJoints> effort{};
};

// Why a datagram was rejected, in the order PROTOCOL.md checks them.
enum class DecodeError : std::uint8_t {
  kOk = 0,
  kTruncated,
  kBadMagic,
  kBadVersion,
  kBadType,
  kBadLength,
  kBadCrc,
  kBadCount,
  kBadField,
  kNonFinite,
};
inline constexpr std::size_t kDecodeErrorCount = 10;

std::string_view to_string(DecodeError e) noexcept;

constexpr std::size_t command_size(std::size_t count) noexcept {
  return kCommandFixedSize + 16 * count;
}
constexpr std::size_t state_size(std::size_t count) noexcept {
  return kStateFixedSize + 24 * count;
}

// Writes the datagram into out; returns its size, or 0 when count is not 1..16, mode or
// flags are out of their domain, or out is too small. Values are written as given (the
// encoder does not check finiteness: the safety layer above it does, and the fuzz and
// codec tests need to produce bad datagrams).
std::size_t encode(const CommandDatagram& msg, std::span<std::uint8_t> out) noexcept;
std::size_t encode(const StateDatagram& msg, std::span<std::uint8_t> out) noexcept;

// Decodes a whole UDP payload; out is only meaningful when kOk is returned.
DecodeError decode(std::span<const std::uint8_t> in, CommandDatagram& out) noexcept;
DecodeError decode(std::span<const std::uint8_t> in, StateDatagram& out) noexcept;

}  // namespace tweezers::hw::protocol
