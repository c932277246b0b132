#pragma once
// Runs a Tracker over an independent sequence and sums the errors of what it publishes
// (u, v at the exposure's start, velocities) and of what it measures (mid-exposure
// positions) against the exact truth. Shared by the tests and the benchmark.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "services/tracker/tracker.hpp"
#include "tests/tracker/independent_frames.hpp"

namespace tweezers::tracker::testing {

struct ErrorStats {
  double sq = 0.0;
  double max = 0.0;
  int n = 0;
  void add(double du, double dv) {
    const double e2 = du * du + dv * dv;
    sq += e2;
    max = std::max(max, std::sqrt(e2));
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sq / n) : 0.0; }
};

struct FeatureErrors {
  ErrorStats measured;    // valid frames: measured_u/v against the mid-exposure truth
  ErrorStats published;   // valid frames: u/v against the exposure-start truth
  ErrorStats velocity;    // valid frames from a track's second: du/dv [px/s]
  ErrorStats normalised;  // published error / position_sd: about 1 per axis when honest
  int valid = 0;
  int frames = 0;
};

struct SequenceErrors {
  FeatureErrors target, tip;
  int acquisitions = 0;
  std::uint64_t target_restarts = 0, tip_restarts = 0;
  std::string summary() const {
    char b[512];
    std::snprintf(b, sizeof b,
                  "target: valid %d/%d measured %.3f (max %.3f) published %.3f (max %.3f) "
                  "vel %.0f px/s | tip: valid %d/%d measured %.3f (max %.3f) published %.3f "
                  "(max %.3f) vel %.0f px/s | acquisitions %d restarts %llu/%llu",
                  target.valid, target.frames, target.measured.rms(), target.measured.max,
                  target.published.rms(), target.published.max, target.velocity.rms(), tip.valid,
                  tip.frames, tip.measured.rms(), tip.measured.max, tip.published.rms(),
                  tip.published.max, tip.velocity.rms(), acquisitions,
                  static_cast<unsigned long long>(target_restarts),
                  static_cast<unsigned long long>(tip_restarts));
    return b;
  }
};

// Frames [first, last) of seq through tracker; frames before `settle` are run but not
// counted (a track's first frame has no velocity yet).
inline void accumulate(const FeatureEstimate& e, const PointTruth& start, const PointTruth& mid,
                       bool count_velocity, FeatureErrors& out) {
  ++out.frames;
  if (!e.valid) return;
  ++out.valid;
  out.measured.add(e.measured_u - mid.u, e.measured_v - mid.v);
  out.published.add(e.u - start.u, e.v - start.v);
  if (count_velocity) out.velocity.add(e.du - start.du, e.dv - start.dv);
  if (e.sd_px > 0.0) out.normalised.add((e.u - start.u) / e.sd_px, (e.v - start.v) / e.sd_px);
}

inline SequenceErrors run_sequence(Tracker& tracker, const IndependentSequence& seq, int frames,
                                   int settle = 1) {
  SequenceErrors s;
  TrackerOutput out;
  int target_run = 0, tip_run = 0;
  for (int k = 0; k < frames; ++k) {
    const IndependentFrame f = seq.frame(k);
    tracker.step(f.view(), f.stamp_ns, out, f.exposure_us);
    if (out.acquisition_ran) ++s.acquisitions;
    target_run = out.target.valid ? target_run + 1 : 0;
    tip_run = out.tip.valid ? tip_run + 1 : 0;
    if (k < settle) continue;
    accumulate(out.target, f.target_start, f.target_mid, target_run >= 2, s.target);
    accumulate(out.tip, f.tip_start, f.tip_mid, tip_run >= 2, s.tip);
  }
  s.target_restarts = out.target_restarts;
  s.tip_restarts = out.tip_restarts;
  return s;
}

}  // namespace tweezers::tracker::testing
