#pragma once
// The simulator's one source of randomness. std::uniform_real_distribution and
// std::normal_distribution are not specified bit for bit, so a seed would give other
// trials on another standard library; the engine (std::mt19937_64) is, and the
// transforms below are ours, so the same seed gives the same trial everywhere.
#include <cstdint>
#include <random>

namespace tweezers::sim {

class SimRng {
 public:
  explicit SimRng(std::uint64_t seed) noexcept : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits (the full double mantissa).
  double unit() noexcept {
    return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
  }
  // Uniform in [lo, hi); lo == hi gives lo (a fixed scenario value).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * unit(); }
  // Standard normal by Box-Muller; the second value is cached so each draw costs one
  // logarithm on average.
  double normal() noexcept;
  double normal(double mean, double sigma) noexcept { return mean + sigma * normal(); }
  std::uint64_t next_u64() noexcept { return engine_(); }

 private:
  std::mt19937_64 engine_;
  double cached_ = 0.0;
  bool has_cached_ = false;
};

}  // namespace tweezers::sim
