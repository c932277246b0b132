// Tracker speed and accuracy on 1280x1024 frames rendered by sim_render (noise sigma 2),
// side by side with ViSP's vpDot2 on the same frames when ViSP is available; the same on
// the independent frames in bench_independent.cpp.
// Each benchmark reports rms_px: the position error over the frames it processed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "services/tracker/acquisition.hpp"
#include "services/tracker/target.hpp"
#include "services/tracker/tracker.hpp"
#include "sim/render/renderer.hpp"

#include "bench/provenance_main.hpp"
#include "bench/tracker/rms.hpp"
#ifdef TWEEZERS_HAVE_VISP
#include "bench/tracker/visp_dot2_loops.hpp"
#endif

namespace {

using namespace tweezers;

struct Frame {
  std::vector<std::uint8_t> pixels;
  double target_u = 0, target_v = 0, radius = 0, tip_u = 0, tip_v = 0;
  tracker::ImageView view() const { return {pixels.data(), 1280, 1024, 1280, 0, 0}; }
};

// A moving sequence, played back and forth so tracking never jumps: the target moves
// 2 px and the tip 1 px per frame.
const std::vector<Frame>& frames() {
  static const std::vector<Frame> all = [] {
    sim_render::SensorConfig sensor;
    sensor.noise_sigma = 2.0;
    sim_render::Renderer renderer(sensor);
    std::vector<Frame> out;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.5, 0.5);
    for (int k = 0; k < 32; ++k) {
      sim_render::Scene s;
      s.frame_seed = static_cast<std::uint64_t>(k);
      s.disc.enabled = true;
      s.disc.u = 1000.0 - 2.0 * k + jitter(rng);
      s.disc.v = 420.0 + 0.7 * k + jitter(rng);
      s.disc.radius = 22.0;
      s.tweezers.enabled = true;
      s.tweezers.tip_u = 500.0 + k + jitter(rng);
      s.tweezers.tip_v = 600.0 + jitter(rng);
      s.tweezers.grip_u = s.tweezers.tip_u - 500.0;
      s.tweezers.grip_v = s.tweezers.tip_v - 180.0;
      Frame f;
      f.pixels.resize(1280 * 1024);
      renderer.render(s, f.pixels);
      f.target_u = s.disc.u;
      f.target_v = s.disc.v;
      f.radius = s.disc.radius;
      f.tip_u = s.tweezers.tip_u;
      f.tip_v = s.tweezers.tip_v;
      out.push_back(std::move(f));
    }
    return out;
  }();
  return all;
}

std::size_t ping_pong(std::size_t i, std::size_t n) {
  const std::size_t p = i % (2 * n - 2);
  return p < n ? p : 2 * n - 2 - p;
}

using tweezers::bench::Rms;

// Whole-frame acquisition of both features plus their sub-pixel refinement.
void run_acquisition(benchmark::State& state, const tracker::TrackerConfig& config) {
  const auto& f = frames();
  tracker::Tracker t(config);
  tracker::TrackerOutput out;
  Rms target, tip;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& fr = f[i++ % f.size()];
    t.reset();
    t.step(fr.view(), i * 1'000'000, out);
    benchmark::DoNotOptimize(out);
    if (out.target.valid)
      target.add(out.target.measured_u - fr.target_u, out.target.measured_v - fr.target_v);
    if (out.tip.valid) tip.add(out.tip.measured_u - fr.tip_u, out.tip.measured_v - fr.tip_v);
  }
  state.counters["target_rms_px"] = target.value();
  state.counters["tip_rms_px"] = tip.value();
  state.counters["found_frac"] =
      static_cast<double>(target.n) / static_cast<double>(state.iterations());
  state.counters["tip_found_frac"] =
      static_cast<double>(tip.n) / static_cast<double>(state.iterations());
  state.counters["scan_step_px"] = config.acquisition.subsample;
}

// The shipped configuration: targets down to 6 px radius, so a scan step of 8 px.
void BM_TrackerAcquisition(benchmark::State& state) {
  run_acquisition(state, tracker::TrackerConfig{});
}
BENCHMARK(BM_TrackerAcquisition)->Unit(benchmark::kMicrosecond);

// The whole-frame scan alone (background, labelling, candidates), without refinement.
void BM_AcquisitionScanOnly(benchmark::State& state) {
  const auto& f = frames();
  const tracker::TrackerConfig c;
  tracker::Acquirer acq(c.acquisition, c.target, c.tip, 1280, 1024);
  tracker::AcquisitionResult r;
  std::size_t i = 0;
  for (auto _ : state) {
    acq.run(f[i++ % f.size()].view(), r);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AcquisitionScanOnly)->Unit(benchmark::kMicrosecond);

// What the tracker does to acquire the target alone (the scan still labels the tweezers
// too): the like-for-like comparison with vpDot2's search, which finds only the disc.
void run_target_acquisition(benchmark::State& state, const tracker::TrackerConfig& c) {
  const auto& f = frames();
  tracker::Acquirer acq(c.acquisition, c.target, c.tip, 1280, 1024);
  tracker::TargetRefiner refiner(c.target, c.acquisition.bright_delta);
  tracker::AcquisitionResult r;
  tracker::TargetMeasurement m;
  Rms target;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& fr = f[i++ % f.size()];
    acq.run(fr.view(), r);
    if (r.target.found) {
      refiner.measure(fr.view(), r.target.x, r.target.y, r.target.radius, r.background, false, m);
      if (m.valid) target.add(m.x - fr.target_u, m.y - fr.target_v);
    }
    benchmark::DoNotOptimize(m);
  }
  state.counters["target_rms_px"] = target.value();
  state.counters["found_frac"] =
      static_cast<double>(target.n) / static_cast<double>(state.iterations());
  state.counters["scan_step_px"] = c.acquisition.subsample;
}

void BM_TargetAcquisition(benchmark::State& state) {
  run_target_acquisition(state, tracker::TrackerConfig{});
}
BENCHMARK(BM_TargetAcquisition)->Unit(benchmark::kMicrosecond);

// Tracking both features in their ROIs (one Tracker::step per frame, no acquisition).
void BM_TrackerRoiTracking(benchmark::State& state) {
  const auto& f = frames();
  tracker::Tracker t(tracker::TrackerConfig{});
  tracker::TrackerOutput out;
  t.step(f[0].view(), 0, out);
  Rms target, tip;
  std::size_t i = 1;
  int acquisitions = 0;
  for (auto _ : state) {
    const Frame& fr = f[ping_pong(i, f.size())];
    t.step(fr.view(), i * 1'000'000, out);
    ++i;
    benchmark::DoNotOptimize(out);
    acquisitions += out.acquisition_ran ? 1 : 0;
    if (out.target.valid)
      target.add(out.target.measured_u - fr.target_u, out.target.measured_v - fr.target_v);
    if (out.tip.valid) tip.add(out.tip.measured_u - fr.tip_u, out.tip.measured_v - fr.tip_v);
  }
  state.counters["target_rms_px"] = target.value();
  state.counters["tip_rms_px"] = tip.value();
  state.counters["acquisitions"] = acquisitions;
}
BENCHMARK(BM_TrackerRoiTracking)->Unit(benchmark::kMicrosecond);

// The target alone in its ROI: the like-for-like comparison with vpDot2::track.
void BM_TrackerRoiTargetOnly(benchmark::State& state) {
  const auto& f = frames();
  const tracker::TrackerConfig config;
  tracker::TargetRefiner refiner(config.target, config.acquisition.bright_delta);
  tracker::TargetMeasurement m;
  double x = f[0].target_u + 1.0, y = f[0].target_v - 1.0, r = 20.0;
  Rms target;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& fr = f[ping_pong(i++, f.size())];
    refiner.measure(fr.view(), x, y, r, 90.0, true, m);
    benchmark::DoNotOptimize(m);
    if (m.valid) {
      target.add(m.x - fr.target_u, m.y - fr.target_v);
      x = m.x;
      y = m.y;
      r = m.radius;
    }
  }
  state.counters["target_rms_px"] = target.value();
}
BENCHMARK(BM_TrackerRoiTargetOnly)->Unit(benchmark::kMicrosecond);

#ifdef TWEEZERS_HAVE_VISP
bench::Dot2Frame dot2_frame(const Frame& fr) {
  return {fr.pixels.data(), 1280, 1024, fr.target_u, fr.target_v};
}

// vpDot2 tracking the disc frame to frame (its own ROI logic), played back and forth.
void BM_VispDot2Tracking(benchmark::State& state) {
  const auto& f = frames();
  Rms target;
  bench::dot2_tracking(
      state, [&](std::size_t i) { return dot2_frame(f[ping_pong(i, f.size())]); },
      [&](double du, double dv) { target.add(du, dv); });
  state.counters["target_rms_px"] = target.value();
}
BENCHMARK(BM_VispDot2Tracking)->Unit(benchmark::kMicrosecond);

// The tracker told what vpDot2's search is told: vpDot2 learns the disc's size from its
// reference dot and accepts blobs down to its size precision of it, so here the smallest
// target is that fraction of the disc's radius, and the scan step follows from it (and
// from the tweezers' shaft width, which then sets it).
void BM_TrackerAcquisitionSizeMatched(benchmark::State& state) {
  bench::VispDot2 dot;
  const Frame& f0 = frames()[0];
  tracker::TrackerConfig config;
  config.target.min_radius_px = dot.size_precision() * f0.radius;
  config.acquisition.subsample =
      tracker::scan_step_for(config.target.min_radius_px, config.tip.shaft_width_px);
  state.counters["min_radius_px"] = config.target.min_radius_px;
  run_acquisition(state, config);
}
BENCHMARK(BM_TrackerAcquisitionSizeMatched)->Unit(benchmark::kMicrosecond);

void BM_TargetAcquisitionSizeMatched(benchmark::State& state) {
  bench::VispDot2 dot;
  tracker::TrackerConfig config;
  config.target.min_radius_px = dot.size_precision() * frames()[0].radius;
  config.acquisition.subsample =
      tracker::scan_step_for(config.target.min_radius_px, config.tip.shaft_width_px);
  run_target_acquisition(state, config);
}
BENCHMARK(BM_TargetAcquisitionSizeMatched)->Unit(benchmark::kMicrosecond);

// vpDot2 finding the disc over the whole frame (searchDotsInArea with a reference dot).
void BM_VispDot2Acquisition(benchmark::State& state) {
  const auto& f = frames();
  Rms target;
  bench::dot2_search(
      state, [&](std::size_t i) { return dot2_frame(f[i % f.size()]); },
      [&](bool found, double du, double dv) {
        if (found) target.add(du, dv);
      });
  state.counters["target_rms_px"] = target.value();
  state.counters["found_frac"] =
      static_cast<double>(target.n) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_VispDot2Acquisition)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
