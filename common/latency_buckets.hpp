#pragma once
// The fixed latency buckets that Prometheus histograms are exported with: upper bounds
// from 10 us to 10 ms (the hops and loops of this pipeline), and 100 ms so a stall is
// told apart from a slow hop. Bucket i counts values <= kLatencyBoundsNs[i] and above
// the bound before it; the last bucket (index kLatencyBounds) counts everything above.
// One list, shared by the nodes (loop lateness in system/diagnostics) and the monitor.
#include <array>
#include <cstddef>
#include <cstdint>

namespace tweezers::common {

inline constexpr std::array<std::uint64_t, 11> kLatencyBoundsNs = {
    10'000,    20'000,    50'000,    100'000,    200'000,    500'000,
    1'000'000, 2'000'000, 5'000'000, 10'000'000, 100'000'000};
inline constexpr std::size_t kLatencyBounds = kLatencyBoundsNs.size();
inline constexpr std::size_t kLatencyBuckets = kLatencyBounds + 1;  // with the overflow

// The bucket a value falls in (kLatencyBounds: above every bound).
constexpr std::size_t latency_bucket(std::uint64_t ns) noexcept {
  std::size_t i = 0;
  while (i < kLatencyBounds && ns > kLatencyBoundsNs[i]) ++i;
  return i;
}

}  // namespace tweezers::common
