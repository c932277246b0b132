#pragma once
// A latency histogram with log-linear buckets (the HdrHistogram idea): exact below
// 128 ns, then 64 buckets per power of two, so any percentile is within 1/64 (1.6 %) of
// the true value, over the whole range of a uint64 in 30 KB, with no allocation after
// construction. A run of hours at 1 kHz keeps exact counts; percentiles are reported as
// the upper edge of their bucket (never optimistic), clamped to the largest value seen.
#include <array>
#include <cstddef>
#include <cstdint>

namespace tweezers::monitor {

class LatencyHistogram {
 public:
  static constexpr int kSubBits = 7;
  static constexpr std::size_t kHalf = std::size_t{1} << (kSubBits - 1);  // 64
  static constexpr std::size_t kBuckets = (64 - kSubBits + 1) * kHalf + kHalf;

  void record(std::uint64_t ns) noexcept;
  void merge(const LatencyHistogram& other) noexcept;
  void clear() noexcept;

  std::uint64_t count() const noexcept { return count_; }
  std::uint64_t min() const noexcept { return count_ == 0 ? 0 : min_; }
  std::uint64_t max() const noexcept { return max_; }
  double mean() const noexcept;
  double sum() const noexcept { return sum_; }
  // Nearest-rank percentile, q in [0, 1]; 0 when empty.
  std::uint64_t percentile(double q) const noexcept;

  static std::size_t bucket_of(std::uint64_t ns) noexcept;
  static std::uint64_t bucket_lower(std::size_t bucket) noexcept;
  static std::uint64_t bucket_upper(std::size_t bucket) noexcept;

 private:
  std::array<std::uint64_t, kBuckets> buckets_{};
  std::uint64_t count_ = 0;
  std::uint64_t min_ = 0;
  std::uint64_t max_ = 0;
  double sum_ = 0.0;
};

}  // namespace tweezers::monitor
