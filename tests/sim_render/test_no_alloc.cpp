// render() allocates nothing once the Renderer is built (DESIGN.md section 7: the sim's
// frame loop runs at up to 1 kHz). Counts calls to operator new in this test binary only,
// as Drake's LimitMalloc tests do.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "sim/render/renderer.hpp"

namespace {
std::atomic<long> allocations{0};
}

[[gnu::noinline]] void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// noinline: inlined into gtest's `new TestClass` (-O2 with the sanitizers), GCC 12 reports
// free() of operator new's memory (-Wmismatched-new-delete), not seeing that the
// replacement above allocates with malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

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
  const long before = allocations.load();
  for (int k = 0; k < 50; ++k) {
    sc.frame_seed = static_cast<std::uint64_t>(k);
    sc.disc.u += 0.37;
    sc.roi = (k % 2 == 0) ? Roi{0, 0, kMaxWidth, kMaxHeight} : Roi{320, 256, 640, 512};
    renderer.render(sc, frame);
  }
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GT(renderer.last_sample_count(), 1);
}

}  // namespace
}  // namespace tweezers::sim_render
