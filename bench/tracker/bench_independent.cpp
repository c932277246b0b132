// Tracker speed and accuracy on the independent frames (tests/tracker/independent_frames:
// not the sim's renderer), side by side with ViSP's vpDot2 on the same frames when ViSP is
// available: the figures bench/README.md compares with the tracker's targets. Part of
// bench_tracker (its main is in bench_tracker.cpp).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench/tracker/rms.hpp"
#include "services/tracker/tracker.hpp"
#include "tests/tracker/independent_frames.hpp"

#ifdef TWEEZERS_HAVE_VISP
#include "bench/tracker/visp_dot2_loops.hpp"
#endif

namespace {

using namespace tweezers;
namespace testing_frames = tweezers::tracker::testing;

using tweezers::bench::Rms;

// The independent frames (tests/tracker/independent_frames.hpp: not the sim's renderer):
// a sphere of radius 11 px on a parabola (0.1 px/frame^2) at the argument's speed in
// px/frame, the tweezers from the right with their apex 25 px beside it, wobbling +-3 px.
// Played forward only (a parabola cannot be played back): 80 frames, then the track
// starts again, its first three frames (acquisitions) outside the timing.
const std::vector<testing_frames::IndependentFrame>& independent(int speed) {
  static std::vector<std::pair<int, std::vector<testing_frames::IndependentFrame>>> cache;
  for (const auto& [s, frames] : cache)
    if (s == speed) return frames;
  testing_frames::SequenceConfig c;
  const double v = speed;
  // From the left half of the frame toward the right, so both stay in view for 80 frames.
  c.path = {.u0 = 640.0 - 36.0 * v,
            .v0 = 560.0 + 10.0 * v,
            .du = 0.9 * v,
            .dv = -0.45 * v,
            .au = -0.02,
            .av = 0.1};
  c.seed = 7 + static_cast<std::uint64_t>(speed);
  const testing_frames::IndependentSequence seq(c);
  std::vector<testing_frames::IndependentFrame> out;
  for (int k = 0; k < 80; ++k) out.push_back(seq.frame(k));
  cache.emplace_back(speed, std::move(out));
  return cache.back().second;
}

// Errors of valid features: rms and max.
struct Errors {
  Rms rms;
  double max = 0;
  int invalid = 0;
  void add(bool valid, double du, double dv) {
    if (!valid) {
      ++invalid;
      return;
    }
    rms.add(du, dv);
    max = std::max(max, std::hypot(du, dv));
  }
};

void report(benchmark::State& state, const char* name, const Errors& e) {
  const std::string n(name);
  state.counters[n + "_rms_px"] = e.rms.value();
  state.counters[n + "_max_px"] = e.max;
  state.counters[n + "_invalid"] = e.invalid;
}

// ROI tracking of both features per frame; errors of the *published* (filtered) features
// against the exposure-start truth.
void BM_IndependentRoiTracking(benchmark::State& state) {
  const auto& f = independent(static_cast<int>(state.range(0)));
  tracker::Tracker t(tracker::TrackerConfig{});
  tracker::TrackerOutput out;
  Errors target, tip;
  std::size_t i = 0;
  int acquisitions = 0;
  constexpr std::size_t kStart = 3;
  for (auto _ : state) {
    std::size_t k = i++ % (f.size() - kStart) + kStart;
    if (k == kStart) {
      state.PauseTiming();
      t.reset();
      for (std::size_t j = 0; j < kStart; ++j)
        t.step(f[j].view(), f[j].stamp_ns, out, f[j].exposure_us);
      state.ResumeTiming();
    }
    const auto& fr = f[k];
    t.step(fr.view(), fr.stamp_ns, out, fr.exposure_us);
    benchmark::DoNotOptimize(out);
    acquisitions += out.acquisition_ran ? 1 : 0;
    target.add(out.target.valid, out.target.u - fr.target_start.u,
               out.target.v - fr.target_start.v);
    tip.add(out.tip.valid, out.tip.u - fr.tip_start.u, out.tip.v - fr.tip_start.v);
  }
  report(state, "target", target);
  report(state, "tip", tip);
  state.counters["acquisitions"] = acquisitions;
}
BENCHMARK(BM_IndependentRoiTracking)->Arg(10)->Arg(15)->Unit(benchmark::kMicrosecond);

// Whole-frame acquisition of both features (reset + step) on the same frames: the raw
// measurements against the mid-exposure truth (a track's first frame has no filter yet).
void BM_IndependentAcquisition(benchmark::State& state) {
  const auto& f = independent(static_cast<int>(state.range(0)));
  tracker::Tracker t(tracker::TrackerConfig{});
  tracker::TrackerOutput out;
  Errors target, tip;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& fr = f[i++ % f.size()];
    t.reset();
    t.step(fr.view(), fr.stamp_ns, out, fr.exposure_us);
    benchmark::DoNotOptimize(out);
    target.add(out.target.valid, out.target.measured_u - fr.target_mid.u,
               out.target.measured_v - fr.target_mid.v);
    tip.add(out.tip.valid, out.tip.measured_u - fr.tip_mid.u, out.tip.measured_v - fr.tip_mid.v);
  }
  report(state, "target", target);
  report(state, "tip", tip);
}
BENCHMARK(BM_IndependentAcquisition)->Arg(10)->Arg(15)->Unit(benchmark::kMicrosecond);

#ifdef TWEEZERS_HAVE_VISP
// vpDot2 on the same independent frames. Its centre of gravity against the mid-exposure
// truth: it has no filter and no exposure model. It finds bright blobs only: the
// tweezers' tip has no vpDot2 counterpart.
bench::Dot2Frame dot2_frame(const std::vector<testing_frames::IndependentFrame>& f, std::size_t i) {
  const auto& fr = f[i % f.size()];
  return {fr.pixels.data(), fr.width,         fr.height, fr.target_mid.u,
          fr.target_mid.v,  i % f.size() == 0};  // played forward only: the track starts again on
                                                 // frame 0
}

void BM_VispDot2IndependentTracking(benchmark::State& state) {
  const auto& f = independent(static_cast<int>(state.range(0)));
  Errors target;
  bench::dot2_tracking(
      state, [&](std::size_t i) { return dot2_frame(f, i); },
      [&](double du, double dv) { target.add(true, du, dv); });
  report(state, "target", target);
}
BENCHMARK(BM_VispDot2IndependentTracking)->Arg(10)->Arg(15)->Unit(benchmark::kMicrosecond);

// vpDot2 finding the disc over the whole independent frame (searchDotsInArea with the
// first frame's dot as reference).
void BM_VispDot2IndependentAcquisition(benchmark::State& state) {
  const auto& f = independent(static_cast<int>(state.range(0)));
  Errors target;
  bench::dot2_search(
      state, [&](std::size_t i) { return dot2_frame(f, i); },
      [&](bool found, double du, double dv) { target.add(found, du, dv); });
  report(state, "target", target);
}
BENCHMARK(BM_VispDot2IndependentAcquisition)->Arg(10)->Arg(15)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
