#pragma once
// Every safety event the bridge counts and reports on system/diagnostics.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tweezers::hw::safety {

enum class Event : std::uint8_t {
  kAccepted,
  kRejectedNonFinite,
  kRejectedRange,
  kRejectedCount,
  kRejectedModelHash,
  kRejectedMode,
  kIgnoredStale,
  kIgnoredFuture,
  kIgnoredOutOfOrder,
  kIgnoredEstop,
  kNewIncarnation,
  kSeqResync,
  kClampedPosition,
  kClampedVelocity,
  kClampedAcceleration,
  kDeadlineHold,
  kEstopEngaged,
  kEstopRearmed,
  kControllerSilent,
  kControllerRecovered,
  kProbeSent,
  kStateRejected,
  kCount_,
};
inline constexpr std::size_t kEventCount = static_cast<std::size_t>(Event::kCount_);

std::string_view to_string(Event e) noexcept;

class Counters {
 public:
  void add(Event e) noexcept { ++values_[static_cast<std::size_t>(e)]; }
  std::uint64_t get(Event e) const noexcept { return values_[static_cast<std::size_t>(e)]; }
  const std::array<std::uint64_t, kEventCount>& all() const noexcept { return values_; }

 private:
  std::array<std::uint64_t, kEventCount> values_{};
};

}  // namespace tweezers::hw::safety
