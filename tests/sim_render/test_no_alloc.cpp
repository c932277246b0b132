// render() allocates nothing once the Renderer is built (DESIGN.md section 7: the sim's
// frame loop runs at up to 1 kHz). Counts every allocation of this test binary
// (tests/support/alloc_counter.hpp).
#include <gtest/gtest.h>

#include <vector>

#include "sim/render/renderer.hpp"
#include "tests/support/alloc_counter.hpp"

namespace tweezers::sim_render {
namespace {

TEST(RendererAllocations, NoneAfterConstruction) {
  SensorConfig sensor;
  sensor.noise_sigma = 2.0;
  Renderer renderer(sensor);
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(kMaxWidth) * kMaxHeight);
  Scene sc;
  sc.exposure_s = 0.001;
  sc.table = {true, 0.0, 800.0, 1280.0, 810.0};
  sc.disc = {true, 640.2, 500.7, 12.5, -5500.0, 300.0};
  sc.tweezers.enabled = true;
  sc.tweezers.tip_u = 610.0;
  sc.tweezers.tip_v = 505.0;
  sc.tweezers.grip_u = 200.0;
  sc.tweezers.grip_v = 300.0;
  sc.tweezers.tip_du = 3000.0;
  renderer.render(sc, frame);  // warm-up outside the count
  const tweezers::test::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    sc.frame_seed = static_cast<std::uint64_t>(k);
    sc.disc.u += 0.37;
    sc.roi = (k % 2 == 0) ? Roi{0, 0, kMaxWidth, kMaxHeight} : Roi{320, 256, 640, 512};
    renderer.render(sc, frame);
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(renderer.last_sample_count(), 1);
}

}  // namespace
}  // namespace tweezers::sim_render
