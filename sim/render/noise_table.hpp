#pragma once
// Sensor noise that costs a memcpy per row: Gaussian samples are drawn once into a table,
// and each frame row reads a stretch of it at an offset hashed from (frame seed, sensor
// row). Because the offset depends only on the sensor row and the column is added to it,
// an ROI is exactly the crop of the full frame, and the same seed gives the same bytes.
#include <cstdint>
#include <vector>

namespace tweezers::sim_render {

class NoiseTable {
 public:
  // Rows start anywhere in the first kPeriod entries; the table is kPeriod + max_width
  // long so a row never wraps. 64 Ki samples keep it in L2 and make repeats between two
  // rows improbable (their offsets collide with probability 1 / 65536).
  static constexpr std::uint32_t kPeriod = 1U << 16;

  // sigma in grey levels (>= 0); the samples are rounded to whole grey levels.
  NoiseTable(double sigma, std::uint64_t seed, int max_width);

  // Rescales the table to another sigma from the unit Gaussians drawn once (64 Ki
  // multiplications, not 32 Ki logarithms and sines): a trial's noise level is drawn per
  // trial, the draws behind it are not. Same values as a table built with that sigma.
  void set_sigma(double sigma);

  // Offset of sensor row y in frame `frame_seed`, in [0, kPeriod).
  static std::uint32_t row_offset(std::uint64_t frame_seed, int y) noexcept;

  // Integer noise, entries [0, kPeriod + max_width).
  const std::int16_t* samples() const noexcept { return samples_.data(); }
  // clamp(grey + noise) for a flat grey, precomputed so flat rows are a copy.
  void fill_flat(std::uint8_t grey, std::vector<std::uint8_t>& out) const;

  double sigma() const noexcept { return sigma_; }

 private:
  double sigma_;
  std::vector<double> unit_;  // kPeriod standard-normal draws
  std::vector<std::int16_t> samples_;
};

// splitmix64: the one hash/RNG step used for noise, so results do not depend on the
// standard library's distributions.
std::uint64_t splitmix64(std::uint64_t& state) noexcept;

}  // namespace tweezers::sim_render
