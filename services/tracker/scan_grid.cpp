#include "services/tracker/scan_grid.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tweezers::tracker {
namespace {

// How many scan rows ahead of the one being read the next ones are prefetched.
constexpr int kPrefetchRows = 2;

// One scan row at a step of 8 (the default's): every 8-byte word's first byte. As whole
// words, the compiler vectorises the loop (loads, a mask and packs), where byte moves
// cost an instruction per sample.
void gather_row8(const std::uint8_t* row, std::uint8_t* g, int gw, int width) noexcept {
  int gx = 0;
  if constexpr (std::endian::native == std::endian::little) {
    const int words = width / 8;  // whole words inside the row
    for (; gx < words; ++gx) {
      std::uint64_t w = 0;
      std::memcpy(&w, row + 8 * static_cast<std::ptrdiff_t>(gx), sizeof w);
      g[gx] = static_cast<std::uint8_t>(w);
    }
  }
  for (; gx < gw; ++gx) g[gx] = row[8 * static_cast<std::ptrdiff_t>(gx)];
}

}  // namespace

void gather_scan_grid(const ImageView& img, int s, int gw, int gh, std::uint8_t* grid) noexcept {
  const std::ptrdiff_t row_step = static_cast<std::ptrdiff_t>(s) * img.stride;
  const std::ptrdiff_t s2 = 2 * s, s3 = 3 * s, s4 = 4 * s;
  for (int gy = 0; gy < gh; ++gy) {
    const std::uint8_t* row = img.data + gy * row_step;
    // Scan rows are far apart, so the hardware prefetcher does not see the next ones
    // coming; asking for them a few rows ahead hides most of the memory latency.
    if (gy + kPrefetchRows < gh) {
      const std::uint8_t* ahead = row + kPrefetchRows * row_step;
      for (int x = 0; x < img.width; x += 64) __builtin_prefetch(ahead + x);
    }
    std::uint8_t* g = grid + static_cast<std::ptrdiff_t>(gy) * gw;
    if (s == 8) {
      gather_row8(row, g, gw, img.width);
      continue;
    }
    // Unrolled by hand: left alone, the compiler emulates a vector gather, which costs
    // more than these plain byte moves.
    const std::uint8_t* p = row;
    int gx = 0;
    for (; gx + 4 <= gw; gx += 4, p += s4) {
      g[gx] = p[0];
      g[gx + 1] = p[s];
      g[gx + 2] = p[s2];
      g[gx + 3] = p[s3];
    }
    for (; gx < gw; ++gx, p += s) g[gx] = *p;
  }
}

double scan_background(const std::uint8_t* grid, int gw, int gh, std::uint32_t* h) noexcept {
  // Every other sample of every other grid row is enough for the mode of a mostly
  // uniform background. Four histograms filled in turn: a background sample after
  // sample hits the same bin, and one histogram would wait on each increment.
  std::fill(h, h + kHistogramSize, 0U);
  for (int gy = 1; gy < gh; gy += 2) {
    const std::uint8_t* g = grid + static_cast<std::ptrdiff_t>(gy) * gw;
    int gx = 1;
    for (; gx + 6 < gw; gx += 8) {
      ++h[g[gx]];
      ++h[256 + g[gx + 2]];
      ++h[512 + g[gx + 4]];
      ++h[768 + g[gx + 6]];
    }
    for (; gx < gw; gx += 2) ++h[g[gx]];
  }
  for (int i = 0; i < 256; ++i) h[i] += h[256 + i] + h[512 + i] + h[768 + i];
  // The mode of a histogram smoothed over 5 levels, so sensor noise does not split it.
  // window holds the counts of levels c-2..c+2.
  std::uint32_t best = 0;
  int best_level = 2;
  std::uint32_t window = 0;
  for (int i = 0; i < 5; ++i) window += h[i];
  for (int c = 2; c <= 253; ++c) {
    if (window > best) {
      best = window;
      best_level = c;
    }
    if (c + 3 < 256) window += h[c + 3];
    window -= h[c - 2];
  }
  // Refine to a fractional level with the mean over the winning window.
  double sum = 0.0;
  double n = 0.0;
  for (int i = best_level - 2; i <= best_level + 2; ++i) {
    const double count = h[i];
    sum += count * i;
    n += count;
  }
  return n > 0.0 ? sum / n : static_cast<double>(best_level);
}

}  // namespace tweezers::tracker
