// Time to render one frame of the catching scene: the sim must keep 1000 fps with room
// for the tracker and the servo on two cores, so a full frame should stay well under
// 300 us.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include "bench/provenance_main.hpp"
#include "sim/render/renderer.hpp"

namespace tweezers::sim_render {
namespace {

enum Flags {
  kNoise = 1,
  kBlur = 2,
  kTable = 4,
  kSmallRoi = 8,
  kNoDisc = 16,
  kNoTweezers = 32,
  kStillHand = 64
};

Scene catching_scene(int flags) {
  Scene sc;
  sc.roi = {0, 0, kMaxWidth, kMaxHeight};
  if (flags & kSmallRoi) sc.roi = {448, 384, 384, 256};
  sc.frame_seed = 1234;
  // Sizes from config/camera/camera.yaml (fx = 2370 px at 0.5 m): the 5 mm grain is 24 px
  // in radius; the 120 mm tweezers, 8 mm wide at the grip and 1.2 mm at the point, about
  // 570 px long, tilted down toward the table, the grain just beyond the tip.
  sc.disc = {true, 665.3, 520.8, 24.0, 0.0, 0.0};
  sc.tweezers.enabled = true;
  sc.tweezers.tip_u = 630.4;
  sc.tweezers.tip_v = 515.2;
  sc.tweezers.grip_u = 110.0;
  sc.tweezers.grip_v = 280.0;
  sc.tweezers.grip_half_width = 19.0;
  sc.tweezers.tip_half_width = 2.8;
  sc.tweezers.point_length = 7.0;
  if (flags & kBlur) {
    // The grain at 1.1 m/s toward the hand (5.2 px in 1 ms), the tweezers at 0.85 m/s
    // (4 px): a 1 ms exposure at 1000 fps.
    sc.exposure_s = 0.001;
    sc.disc.du = -5214.0;
    sc.tweezers.tip_du = 4000.0;
    sc.tweezers.grip_du = 4000.0;
    sc.tweezers.tip_dv = 500.0;
  }
  if (flags & kTable) sc.table = {true, 0.0, 540.0, 1280.0, 548.0};
  if (flags & kStillHand) sc.tweezers.tip_du = sc.tweezers.grip_du = sc.tweezers.tip_dv = 0.0;
  if (flags & kNoDisc) sc.disc.enabled = false;
  if (flags & kNoTweezers) sc.tweezers.enabled = false;
  return sc;
}

void BM_RenderFrame(benchmark::State& state) {
  const int flags = static_cast<int>(state.range(0));
  SensorConfig sensor;
  sensor.noise_sigma = (flags & kNoise) ? 2.0 : 0.0;
  Renderer renderer(sensor);
  const Scene sc = catching_scene(flags);
  std::vector<std::uint8_t> frame(static_cast<std::size_t>(kMaxWidth) * kMaxHeight);
  // The fastest frame as well as the mean: on a shared 2-core machine the mean carries
  // other processes' preemptions, the minimum is what the renderer itself costs.
  double fastest_us = 1e30;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    renderer.render(sc, frame);
    benchmark::DoNotOptimize(frame.data());
    benchmark::ClobberMemory();
    const std::chrono::duration<double, std::micro> took = std::chrono::steady_clock::now() - start;
    fastest_us = std::min(fastest_us, took.count());
  }
  state.counters["min_us"] = fastest_us;
  state.counters["blur_samples"] = renderer.last_sample_count();
  state.counters["pixels"] = static_cast<double>(sc.roi.width) * sc.roi.height;
}

BENCHMARK(BM_RenderFrame)
    ->ArgName("flags")
    ->Arg(0)
    ->Arg(kNoise)
    ->Arg(kBlur)
    ->Arg(kNoise | kBlur)
    ->Arg(kNoise | kBlur | kTable)
    ->Arg(kNoise | kBlur | kTable | kSmallRoi)
    ->Arg(kNoise | kBlur | kStillHand)
    ->Arg(kNoise | kBlur | kNoDisc)
    ->Arg(kNoise | kBlur | kNoTweezers)
    ->Arg(kNoise | kNoDisc | kNoTweezers)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tweezers::sim_render

TWEEZERS_BENCHMARK_MAIN();
