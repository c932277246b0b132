#pragma once
// The vpDot2 side of the tracker benchmarks, written once for both frame sets (the sim's
// renderer in bench_tracker.cpp, the independent frames in bench_independent.cpp):
// tracking frame to frame, re-initialised on the truth where it loses the blob, and the
// whole-frame search. Each benchmark says which frame an iteration sees and where the
// blob truly is; the loops time vpDot2 and hand each position error back.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>

#include "bench/tracker/visp_dot2.hpp"

namespace tweezers::bench {

// A frame as vpDot2 sees it: grey pixels and where the blob truly is.
struct Dot2Frame {
  const std::uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
  double u = 0.0, v = 0.0;
  bool restart = false;  // a new track starts here: initialised, not tracked
};

// Grey levels [130, 255]: the tracker's threshold on the sim's frames (background 90 +
// bright_delta 40); the sphere's limb is ~140, the background ~92.
inline bool dot2_init(VispDot2& dot, const Dot2Frame& f) {
  return dot.init(f.pixels, f.width, f.height, f.u, f.v, 130, 255);
}

// vpDot2 tracking, initialised on frame_at(0); iteration k sees frame_at(k) from 1 on.
// on_error(du, dv) gets each tracked position's error; a lost blob counts as a failure
// and is initialised again on the truth. Counter "failures".
template <class FrameAt, class OnError>
void dot2_tracking(benchmark::State& state, FrameAt frame_at, OnError on_error) {
  VispDot2 dot;
  if (!dot2_init(dot, frame_at(std::size_t{0}))) {
    state.SkipWithError("vpDot2 initTracking failed");
    return;
  }
  std::size_t i = 1;
  int failures = 0;
  for (auto _ : state) {
    const Dot2Frame fr = frame_at(i++);
    double u = 0, v = 0;
    if (!fr.restart && dot.track(fr.pixels, fr.width, fr.height, u, v)) {
      on_error(u - fr.u, v - fr.v);
    } else {
      if (!fr.restart) ++failures;
      dot2_init(dot, fr);
    }
  }
  state.counters["failures"] = failures;
}

// vpDot2 searching the whole frame for blobs like frame_at(0)'s (searchDotsInArea with
// it as the reference dot); iteration k sees frame_at(k). on_search(found, du, dv) gets
// each search's result and, when found, its error.
template <class FrameAt, class OnSearch>
void dot2_search(benchmark::State& state, FrameAt frame_at, OnSearch on_search) {
  VispDot2 dot;
  if (!dot2_init(dot, frame_at(std::size_t{0}))) {
    state.SkipWithError("vpDot2 initTracking failed");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Dot2Frame fr = frame_at(i++);
    double u = 0, v = 0;
    const bool found = dot.search(fr.pixels, fr.width, fr.height, u, v);
    on_search(found, u - fr.u, v - fr.v);
  }
}

}  // namespace tweezers::bench
