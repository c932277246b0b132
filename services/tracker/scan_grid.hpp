#pragma once
// The acquisition's scan (acquisition.hpp): every step-th pixel of every step-th row of a
// frame copied into a small grid in one pass, and the background grey as the mode of the
// grid's levels. Plain arrays; nothing allocates.
#include <cstdint>

#include "services/tracker/image.hpp"

namespace tweezers::tracker {

// Four interleaved 256-bin histograms (scan_background's workspace).
inline constexpr int kHistogramSize = 4 * 256;

// grid[gy * gw + gx] = pixel (gx * step, gy * step) of img, gx < gw, gy < gh; the caller
// checks that (gw - 1) * step < img.width and (gh - 1) * step < img.height.
void gather_scan_grid(const ImageView& img, int step, int gw, int gh, std::uint8_t* grid) noexcept;

// The mode of every other sample of every other row of the grid (gw x gh), smoothed over 5
// levels and refined to a fraction with the mean over them. histogram: kHistogramSize
// counters of workspace.
double scan_background(const std::uint8_t* grid, int gw, int gh, std::uint32_t* histogram) noexcept;

}  // namespace tweezers::tracker
