#include "services/monitor/deadline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tweezers::monitor {

std::uint64_t deadline_period_ns(double rate_hz, double factor) {
  if (!std::isfinite(rate_hz) || rate_hz < 0.0) {
    throw std::invalid_argument("rate " + std::to_string(rate_hz) + " Hz is not a rate");
  }
  if (!std::isfinite(factor) || factor < 1.0) {
    throw std::invalid_argument("deadline factor " + std::to_string(factor) +
                                " must be at least 1 (a deadline shorter than the period "
                                "is always missed)");
  }
  if (rate_hz == 0.0) return 0;
  return static_cast<std::uint64_t>(std::llround(factor * 1e9 / rate_hz));
}

double rate_hz(std::uint64_t count_before, std::uint64_t count_now, std::uint64_t before_ns,
               std::uint64_t now_ns) noexcept {
  if (now_ns <= before_ns || count_now < count_before) return 0.0;
  return static_cast<double>(count_now - count_before) * 1e9 /
         static_cast<double>(now_ns - before_ns);
}

void GapTracker::on_sample(std::uint64_t arrival_ns) noexcept {
  if (samples_ > 0 && arrival_ns > last_ns_) {
    const std::uint64_t gap = arrival_ns - last_ns_;
    max_gap_ns_ = std::max(max_gap_ns_, gap);
    if (deadline_ns_ > 0 && gap > deadline_ns_) {
      missed_ += gap / deadline_ns_;
      ++gaps_;
    }
  }
  if (samples_ == 0 || arrival_ns > last_ns_) last_ns_ = arrival_ns;
  ++samples_;
}

std::uint64_t GapTracker::missed(std::uint64_t now_ns) const noexcept {
  if (deadline_ns_ == 0 || samples_ == 0 || now_ns <= last_ns_) return missed_;
  return missed_ + (now_ns - last_ns_) / deadline_ns_;
}

std::uint64_t GapTracker::max_gap_ns(std::uint64_t now_ns) const noexcept {
  if (samples_ == 0 || now_ns <= last_ns_) return max_gap_ns_;
  return std::max(max_gap_ns_, now_ns - last_ns_);
}

}  // namespace tweezers::monitor
