#pragma once
// What tweezers-topic hz and delay compute, on plain numbers (no DDS).
#include <cstdint>
#include <string>
#include <vector>

namespace tweezers::topic {

// Rate and period spread over the arrivals seen (ros2 topic hz: rate, min, max, std dev).
class PeriodStats {
 public:
  void add(std::uint64_t t_ns) noexcept;
  std::uint64_t samples() const noexcept { return n_; }
  double rate_hz() const noexcept;
  double min_ms() const noexcept { return periods_ ? min_ns_ * 1e-6 : 0.0; }
  double max_ms() const noexcept { return periods_ ? max_ns_ * 1e-6 : 0.0; }
  double mean_ms() const noexcept { return periods_ ? mean_ns_ * 1e-6 : 0.0; }
  double std_ms() const noexcept;
  void reset() noexcept { *this = PeriodStats(); }

 private:
  std::uint64_t n_ = 0;
  std::uint64_t periods_ = 0;
  std::uint64_t last_ = 0;
  double mean_ns_ = 0.0;
  double m2_ = 0.0;  // Welford's running sum of squared deviations
  double min_ns_ = 0.0;
  double max_ns_ = 0.0;
};

// One hop of a Trace: from one stamp to the next, both non-zero.
struct Hop {
  const char* name;
  double us;
};
// The hops a Trace holds, in pipeline order: camera (exposure -> frame written), tracker
// (frame -> features), servo (features -> command), apply (command -> applied) and end to
// end (exposure -> applied). Stamps are on one host's clock (PTP across hosts).
std::vector<Hop> hops_of(std::uint64_t exposure_ns, std::uint64_t frame_pub_ns,
                         std::uint64_t features_pub_ns, std::uint64_t command_pub_ns,
                         std::uint64_t applied_ns);

// Per hop: count, mean, p50, p99 and max, from every value kept.
class DelayStats {
 public:
  void add(const std::vector<Hop>& hops);
  struct Row {
    std::string hop;
    std::uint64_t n = 0;
    double mean_us = 0, p50_us = 0, p99_us = 0, max_us = 0;
  };
  std::vector<Row> rows() const;
  void reset() { hops_.clear(); }

 private:
  std::vector<std::pair<std::string, std::vector<double>>> hops_;
};

}  // namespace tweezers::topic
