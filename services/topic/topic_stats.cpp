#include "services/topic/topic_stats.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::topic {

void PeriodStats::add(std::uint64_t t_ns) noexcept {
  if (n_++ == 0 || t_ns < last_) {
    last_ = t_ns;
    return;
  }
  const double p = static_cast<double>(t_ns - last_);
  last_ = t_ns;
  ++periods_;
  if (periods_ == 1) {
    min_ns_ = max_ns_ = p;
  } else {
    min_ns_ = std::min(min_ns_, p);
    max_ns_ = std::max(max_ns_, p);
  }
  const double d = p - mean_ns_;
  mean_ns_ += d / static_cast<double>(periods_);
  m2_ += d * (p - mean_ns_);
}

double PeriodStats::rate_hz() const noexcept {
  return mean_ns_ > 0 ? 1e9 / mean_ns_ : 0.0;
}

double PeriodStats::std_ms() const noexcept {
  return periods_ > 1 ? std::sqrt(m2_ / static_cast<double>(periods_ - 1)) * 1e-6 : 0.0;
}

std::vector<Hop> hops_of(std::uint64_t exposure_ns, std::uint64_t frame_pub_ns,
                         std::uint64_t features_pub_ns, std::uint64_t command_pub_ns,
                         std::uint64_t applied_ns) {
  std::vector<Hop> out;
  const auto hop = [&](const char* name, std::uint64_t from, std::uint64_t to) {
    if (from != 0 && to != 0 && to >= from) {
      out.push_back({name, static_cast<double>(to - from) * 1e-3});
    }
  };
  hop("camera", exposure_ns, frame_pub_ns);
  hop("tracker", frame_pub_ns, features_pub_ns);
  hop("servo", features_pub_ns, command_pub_ns);
  hop("apply", command_pub_ns, applied_ns);
  hop("end_to_end", exposure_ns, applied_ns);
  return out;
}

void DelayStats::add(const std::vector<Hop>& hops) {
  for (const Hop& h : hops) {
    auto it =
        std::find_if(hops_.begin(), hops_.end(), [&](const auto& e) { return e.first == h.name; });
    if (it == hops_.end()) {
      hops_.emplace_back(h.name, std::vector<double>{});
      it = hops_.end() - 1;
    }
    it->second.push_back(h.us);
  }
}

std::vector<DelayStats::Row> DelayStats::rows() const {
  std::vector<Row> out;
  for (const auto& [name, values] : hops_) {
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    Row r;
    r.hop = name;
    r.n = v.size();
    double sum = 0;
    for (double x : v) sum += x;
    r.mean_us = v.empty() ? 0 : sum / static_cast<double>(v.size());
    const auto at = [&](double q) {
      return v.empty() ? 0.0 : v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
    };
    r.p50_us = at(0.5);
    r.p99_us = at(0.99);
    r.max_us = v.empty() ? 0 : v.back();
    out.push_back(r);
  }
  return out;
}

}  // namespace tweezers::topic
