#include "sim/render/noise_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tweezers::sim_render {

std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

NoiseTable::NoiseTable(double sigma, std::uint64_t seed, int max_width)
    : sigma_(sigma),
      unit_(kPeriod),
      samples_(kPeriod + static_cast<std::size_t>(std::max(0, max_width))) {
  std::uint64_t state = seed;
  // Box-Muller on 53-bit uniforms; u1 in (0, 1] so the log is finite.
  const auto uniform = [&state] {
    return static_cast<double>((splitmix64(state) >> 11) + 1) * 0x1.0p-53;
  };
  for (std::size_t i = 0; i < kPeriod; i += 2) {
    const double radius = std::sqrt(-2.0 * std::log(uniform()));
    const double angle = 2.0 * std::numbers::pi * uniform();
    unit_[i] = radius * std::cos(angle);
    unit_[i + 1] = radius * std::sin(angle);
  }
  set_sigma(sigma);
}

void NoiseTable::set_sigma(double sigma) {
  sigma_ = sigma;
  for (std::size_t i = 0; i < kPeriod; ++i) {
    samples_[i] =
        static_cast<std::int16_t>(std::clamp(std::round(sigma * unit_[i]), -255.0, 255.0));
  }
  std::copy_n(samples_.begin(), samples_.size() - kPeriod, samples_.begin() + kPeriod);
}

std::uint32_t NoiseTable::row_offset(std::uint64_t frame_seed, int y) noexcept {
  std::uint64_t state = frame_seed ^ (static_cast<std::uint64_t>(y) * 0xD1B54A32D192ED03ULL);
  return static_cast<std::uint32_t>(splitmix64(state) & (kPeriod - 1));
}

void NoiseTable::fill_flat(std::uint8_t grey, std::vector<std::uint8_t>& out) const {
  out.resize(samples_.size());
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    out[i] = static_cast<std::uint8_t>(std::clamp(grey + samples_[i], 0, 255));
  }
}

}  // namespace tweezers::sim_render
