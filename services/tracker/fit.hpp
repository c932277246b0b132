#pragma once
// Small least-squares fits and a profile edge locator shared by the target and tip
// refiners. Plain arrays in, plain numbers out; nothing allocates.
#include <cstddef>

namespace tweezers::tracker {

// Fractional index where profile p (n samples) first crosses thr when walking from
// `start` in direction dir (+1 or -1); the crossing is interpolated linearly between the
// two samples that straddle it. False when it never crosses.
bool find_crossing(const double* p, int n, int start, int dir, double thr, double& pos) noexcept;

// Mean of p[first..last] (clamped to [0, n)); false when the range is empty.
bool mean_range(const double* p, int n, int first, int last, double& mean) noexcept;

struct CircleFit {
  bool ok = false;
  double cx = 0.0;
  double cy = 0.0;
  double r = 0.0;
  double rms = 0.0;  // of the radial residuals of the points used
  int used = 0;
};

// Algebraic (Kasa) circle fit to the points with use[i] set, then one pass that drops
// points whose radial residual is an outlier (3 robust sigmas, at least reject_floor px)
// and refits. use[] is updated to the points kept; residual[] is workspace of size n.
CircleFit fit_circle(const double* x, const double* y, bool* use, double* residual, int n,
                     double reject_floor) noexcept;

struct LineFit {
  bool ok = false;
  double px = 0.0;  // a point on the line (the centroid of the points)
  double py = 0.0;
  double dx = 1.0;  // unit direction
  double dy = 0.0;
  double rms = 0.0;  // of the perpendicular residuals
};

// Total least-squares line through the points with use[i] set.
LineFit fit_line(const double* x, const double* y, const bool* use, int n) noexcept;

// Median of v[0..n) by partial selection; v is reordered.
double median_inplace(double* v, int n) noexcept;

}  // namespace tweezers::tracker
