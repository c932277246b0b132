#pragma once
// Small least-squares fits and a profile edge locator shared by the target and tip
// refiners. Plain arrays in, plain numbers out; nothing allocates.
#include <cstddef>

namespace tweezers::tracker {

// Fractional index where profile p (n samples) first crosses thr when walking from
// `start` in direction dir (+1 or -1); the crossing is interpolated linearly between the
// two samples that straddle it. False when it never crosses. Inline, as mean_range: both
// run several times per section or ray, on a few samples each.
inline bool find_crossing(const double* p, int n, int start, int dir, double thr,
                          double& pos) noexcept {
  if (start < 0 || start >= n) return false;
  const bool above = p[start] >= thr;
  for (int k = start + dir; k >= 0 && k < n; k += dir) {
    if ((p[k] >= thr) != above) {
      const int j = k - dir;
      const double d = p[k] - p[j];
      const double f = d != 0.0 ? (thr - p[j]) / d : 0.5;
      pos = j + f * dir;
      return true;
    }
  }
  return false;
}

// Mean of p[first..last] (clamped to [0, n)); false when the range is empty.
inline bool mean_range(const double* p, int n, int first, int last, double& mean) noexcept {
  first = first > 0 ? first : 0;
  last = last < n - 1 ? last : n - 1;
  if (last < first) return false;
  double s = 0.0;
  for (int k = first; k <= last; ++k) s += p[k];
  mean = s / (last - first + 1);
  return true;
}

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
