// The acquisition's scan grid (services/tracker/scan_grid): the gathered samples are the
// frame's pixels at every step-th column and row, whatever the step, width and stride,
// and the background is the mode of the grid's levels.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "services/tracker/scan_grid.hpp"

namespace tweezers::tracker {
namespace {

TEST(TrackerScanGrid, GatheredSamplesAreThePixelsAtTheStep) {
  std::mt19937 rng(3);
  for (const int step : {8, 5, 3}) {
    for (const int width : {203, 208, 1280}) {
      const int height = 77, stride = width + 13;
      std::vector<std::uint8_t> pixels(static_cast<std::size_t>(stride) * height);
      for (auto& p : pixels) p = static_cast<std::uint8_t>(rng());
      const ImageView img{pixels.data(), width, height, stride, 0, 0};
      const int gw = (width - 1) / step + 1, gh = (height - 1) / step + 1;
      std::vector<std::uint8_t> grid(static_cast<std::size_t>(gw) * gh, 0);
      gather_scan_grid(img, step, gw, gh, grid.data());
      for (int gy = 0; gy < gh; ++gy)
        for (int gx = 0; gx < gw; ++gx)
          ASSERT_EQ(grid[static_cast<std::size_t>(gy) * gw + gx], img.at(gx * step, gy * step))
              << "step " << step << " width " << width << " at " << gx << "," << gy;
    }
  }
}

TEST(TrackerScanGrid, BackgroundIsTheModeOfTheLevels) {
  // A background of 90 and 91 (equal shares) with a bright and a dark patch.
  const int gw = 160, gh = 128;
  std::vector<std::uint8_t> grid(static_cast<std::size_t>(gw) * gh);
  for (int gy = 0; gy < gh; ++gy)
    for (int gx = 0; gx < gw; ++gx)
      grid[static_cast<std::size_t>(gy) * gw + gx] = static_cast<std::uint8_t>(
          gx < 20 && gy < 20 ? 200 : (gx > 100 && gy > 60 ? 25 : 90 + (gx / 2) % 2));
  std::vector<std::uint32_t> histogram(kHistogramSize);
  EXPECT_NEAR(scan_background(grid.data(), gw, gh, histogram.data()), 90.5, 0.05);
}

}  // namespace
}  // namespace tweezers::tracker
