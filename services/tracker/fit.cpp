#include "services/tracker/fit.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::tracker {

double median_inplace(double* v, int n) noexcept {
  if (n <= 0) return 0.0;
  std::nth_element(v, v + n / 2, v + n);
  return v[n / 2];
}

namespace {

// Pixel distances need none of std::hypot's care for overflow, and it is a library call.
double distance(double dx, double dy) noexcept {
  return std::sqrt(dx * dx + dy * dy);
}

// Mean of the used points (mx, my); returns how many were used (0 leaves the means 0).
int masked_mean(const double* x, const double* y, const bool* use, int n, double& mx,
                double& my) noexcept {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    mx += x[i];
    my += y[i];
    ++m;
  }
  if (m > 0) {
    mx /= m;
    my /= m;
  }
  return m;
}

// Kasa fit: minimise sum (x^2 + y^2 + D x + E y + F)^2 over the used points, centred on
// their mean for conditioning.
CircleFit kasa(const double* x, const double* y, const bool* use, int n) noexcept {
  CircleFit f;
  double mx = 0, my = 0;
  const int m = masked_mean(x, y, use, n, mx, my);
  if (m < 5) return f;
  double suu = 0, suv = 0, svv = 0, suuu = 0, svvv = 0, suvv = 0, svuu = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    const double u = x[i] - mx;
    const double v = y[i] - my;
    suu += u * u;
    suv += u * v;
    svv += v * v;
    suuu += u * u * u;
    svvv += v * v * v;
    suvv += u * v * v;
    svuu += v * u * u;
  }
  // [suu suv; suv svv] [uc; vc] = 0.5 [suuu + suvv; svvv + svuu]
  const double det = suu * svv - suv * suv;
  if (std::abs(det) < 1e-12) return f;
  const double b1 = 0.5 * (suuu + suvv);
  const double b2 = 0.5 * (svvv + svuu);
  const double uc = (b1 * svv - b2 * suv) / det;
  const double vc = (suu * b2 - suv * b1) / det;
  f.cx = uc + mx;
  f.cy = vc + my;
  f.r = std::sqrt(uc * uc + vc * vc + (suu + svv) / m);
  f.used = m;
  f.ok = std::isfinite(f.cx) && std::isfinite(f.cy) && std::isfinite(f.r);
  return f;
}

double rms_residual(const CircleFit& f, const double* x, const double* y, const bool* use,
                    int n) noexcept {
  double s = 0;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    const double d = distance(x[i] - f.cx, y[i] - f.cy) - f.r;
    s += d * d;
    ++m;
  }
  return m > 0 ? std::sqrt(s / m) : 0.0;
}

}  // namespace

CircleFit fit_circle(const double* x, const double* y, bool* use, double* residual, int n,
                     double reject_floor) noexcept {
  CircleFit f = kasa(x, y, use, n);
  if (!f.ok) return f;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (use[i]) residual[m++] = std::abs(distance(x[i] - f.cx, y[i] - f.cy) - f.r);
  }
  const double mad = median_inplace(residual, m);
  const double limit = std::max(3.0 * 1.4826 * mad, reject_floor);
  bool dropped = false;
  for (int i = 0; i < n; ++i) {
    if (use[i] && std::abs(distance(x[i] - f.cx, y[i] - f.cy) - f.r) > limit) {
      use[i] = false;
      dropped = true;
    }
  }
  if (dropped) f = kasa(x, y, use, n);
  if (f.ok) f.rms = rms_residual(f, x, y, use, n);
  return f;
}

LineFit fit_line(const double* x, const double* y, const bool* use, int n) noexcept {
  LineFit f;
  double mx = 0, my = 0;
  const int m = masked_mean(x, y, use, n, mx, my);
  if (m < 2) return f;
  double cxx = 0, cxy = 0, cyy = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    const double u = x[i] - mx;
    const double v = y[i] - my;
    cxx += u * u;
    cxy += u * v;
    cyy += v * v;
  }
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  f.px = mx;
  f.py = my;
  f.dx = std::cos(angle);
  f.dy = std::sin(angle);
  double s = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i]) continue;
    const double d = -(x[i] - mx) * f.dy + (y[i] - my) * f.dx;
    s += d * d;
  }
  f.rms = std::sqrt(s / m);
  f.ok = true;
  return f;
}

}  // namespace tweezers::tracker
