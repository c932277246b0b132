#include "services/monitor/histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace tweezers::monitor {

std::size_t LatencyHistogram::bucket_of(std::uint64_t ns) noexcept {
  if (ns < (std::uint64_t{1} << kSubBits)) return static_cast<std::size_t>(ns);
  const int msb = std::bit_width(ns) - 1;  // >= kSubBits
  const int shift = msb - kSubBits + 1;
  const std::uint64_t top = ns >> shift;  // in [kHalf, 2 kHalf)
  return static_cast<std::size_t>(shift) * kHalf + static_cast<std::size_t>(top);
}

std::uint64_t LatencyHistogram::bucket_lower(std::size_t bucket) noexcept {
  if (bucket < (std::size_t{1} << kSubBits)) return bucket;
  const std::size_t shift = bucket / kHalf - 1;
  const std::uint64_t top = bucket - shift * kHalf;
  return top << shift;
}

std::uint64_t LatencyHistogram::bucket_upper(std::size_t bucket) noexcept {
  if (bucket < (std::size_t{1} << kSubBits)) return bucket;
  const std::size_t shift = bucket / kHalf - 1;
  return bucket_lower(bucket) + ((std::uint64_t{1} << shift) - 1);
}

void LatencyHistogram::record(std::uint64_t ns) noexcept {
  ++buckets_[bucket_of(ns)];
  min_ = count_ == 0 ? ns : std::min(min_, ns);
  max_ = std::max(max_, ns);
  ++count_;
  sum_ += static_cast<double>(ns);
}

void LatencyHistogram::merge(const LatencyHistogram& other) noexcept {
  if (other.count_ == 0) return;
  for (std::size_t i = 0; i < kBuckets; ++i) buckets_[i] += other.buckets_[i];
  min_ = count_ == 0 ? other.min_ : std::min(min_, other.min_);
  max_ = std::max(max_, other.max_);
  count_ += other.count_;
  sum_ += other.sum_;
}

void LatencyHistogram::clear() noexcept {
  buckets_.fill(0);
  count_ = 0;
  min_ = 0;
  max_ = 0;
  sum_ = 0.0;
}

double LatencyHistogram::mean() const noexcept {
  return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_);
}

std::uint64_t LatencyHistogram::percentile(double q) const noexcept {
  if (count_ == 0) return 0;
  q = std::clamp(q, 0.0, 1.0);
  const double rank_d = std::ceil(q * static_cast<double>(count_));
  const std::uint64_t rank = rank_d < 1.0 ? 1 : static_cast<std::uint64_t>(rank_d);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBuckets; ++i) {
    seen += buckets_[i];
    if (seen >= rank) return std::clamp(bucket_upper(i), min_, max_);
  }
  return max_;
}

}  // namespace tweezers::monitor
