#pragma once
// The stamps every pipeline message carries (idl msgs::Trace) as plain data, and the one
// rule for the interval between two of them. The monitor's stage latencies and the trial
// runner's lockstep cycle breakdown both measure with it, so a stage means the same in
// both. Each stage fills its own field; a field never stamped is 0.
#include <cstdint>
#include <optional>

namespace tweezers::common {

struct TraceStamps {
  std::uint64_t frame_seq = 0;
  std::uint64_t exposure_ns = 0;
  std::uint64_t frame_pub_ns = 0;
  std::uint64_t features_pub_ns = 0;
  std::uint64_t command_pub_ns = 0;
  std::uint64_t applied_ns = 0;
};

// later - earlier when both are stamped and in order. A stage whose stamps are missing
// (a hold command sent without features) or reversed (a clock step, two hosts' clocks)
// says nothing about the stage: no interval, rather than a zero or a wrapped one.
inline std::optional<std::uint64_t> stamp_delta(std::uint64_t earlier,
                                                std::uint64_t later) noexcept {
  if (earlier == 0 || later == 0 || later < earlier) return std::nullopt;
  return later - earlier;
}

}  // namespace tweezers::common
