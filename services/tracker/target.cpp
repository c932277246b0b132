#include "services/tracker/target.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "services/tracker/fit.hpp"

namespace tweezers::tracker {
namespace {
// The inside level is read just past the anti-aliasing ramp (which bilinear sampling
// widens to +-1 px): a shaded ball's brightness changes fast near its limb, so a level read
// deeper inside would set the half-way threshold too high on the lit side.
constexpr double kInsideNear = 1.1;
constexpr double kInsideFar = 1.6;
constexpr double kOutsideNear = 1.5;
constexpr double kOutsideFar = 3.0;
constexpr int kMaxSamples = 512;
}  // namespace

TargetRefiner::TargetRefiner(const TargetConfig& config, double bright_delta)
    : config_(config), bright_delta_(bright_delta) {
  const auto n = static_cast<std::size_t>(config_.rays);
  cos_.resize(n);
  sin_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    cos_[k] = std::cos(a);
    sin_[k] = std::sin(a);
  }
  profile_.resize(kMaxSamples);
  ex_.resize(n);
  ey_.resize(n);
  residual_.resize(n);
  outside_.resize(n);
  use_ = std::make_unique<bool[]>(n);
}

int TargetRefiner::search(const ImageView& img, double cx, double cy, double r, double range,
                          double step, double background, bool local_threshold) noexcept {
  const double reach = std::max(range, kOutsideFar);
  const double t0 = std::max(0.5, r - reach);
  const double t1 = r + reach;
  const int n = std::min(kMaxSamples, static_cast<int>((t1 - t0) / step) + 1);
  double* p = profile_.data();
  int found = 0;
  for (std::size_t k = 0; k < cos_.size(); ++k) {
    use_[k] = false;
    bool inside_image = true;
    for (int j = 0; j < n && inside_image; ++j) {
      const double t = t0 + j * step;
      inside_image = sample_bilinear(img, cx + cos_[k] * t, cy + sin_[k] * t, p[j]);
    }
    if (!inside_image) continue;
    auto index_of = [&](double t) { return static_cast<int>(std::lround((t - t0) / step)); };
    double inside = 0, outside = 0;
    if (!mean_range(p, n, index_of(r - kInsideFar), index_of(r - kInsideNear), inside) ||
        !mean_range(p, n, index_of(r + kOutsideNear), index_of(r + kOutsideFar), outside))
      continue;
    double thr = background + 0.5 * bright_delta_;
    if (local_threshold) {
      // Occluded (the tweezers outside the edge) or not the disc's edge at all.
      if (std::abs(outside - background) > 0.5 * bright_delta_) continue;
      if (inside - outside < 0.5 * bright_delta_) continue;
      thr = 0.5 * (inside + outside);
    }
    // Walk in from the outside: the disc's interior shading cannot fake an edge there.
    const int start = std::min(n - 1, index_of(r + range));
    if (p[start] >= thr) continue;
    double pos = 0;
    if (!find_crossing(p, n, start, -1, thr, pos)) continue;
    const double t = t0 + pos * step;
    if (t < r - range) continue;
    ex_[k] = cx + cos_[k] * t;
    ey_[k] = cy + sin_[k] * t;
    outside_[k] = outside;
    use_[k] = true;
    ++found;
  }
  return found;
}

void TargetRefiner::measure(const ImageView& img, double x0, double y0, double r0,
                            double background, TargetMeasurement& out) noexcept {
  out = TargetMeasurement{};
  const int rays = config_.rays;
  const int min_points = std::max(5, static_cast<int>(config_.min_inlier_fraction * rays));
  double cx = x0, cy = y0, r = std::clamp(r0, config_.min_radius_px, config_.max_radius_px);
  // A coarse round with a fixed threshold brings the centre within a pixel or so; the
  // fine rounds use each ray's own half-way level around the fitted edge.
  const double ranges[3] = {config_.search_px, 2.0, 1.5};
  const double steps[3] = {0.5, 0.25, 0.25};
  CircleFit fit;
  for (int round = 0; round < 3; ++round) {
    const int found = search(img, cx, cy, r, ranges[round], steps[round], background, round > 0);
    if (found < min_points) return;
    fit = fit_circle(ex_.data(), ey_.data(), use_.get(), residual_.data(), rays, 0.3);
    if (!fit.ok || fit.used < min_points) return;
    cx = fit.cx;
    cy = fit.cy;
    r = fit.r;
    if (r < 0.5 * config_.min_radius_px || r > 1.5 * config_.max_radius_px) return;
  }
  out.x = cx;
  out.y = cy;
  out.radius = r;
  out.rms = fit.rms;
  double level = 0;
  for (std::size_t k = 0; k < outside_.size(); ++k) {
    if (use_[k]) level += outside_[k];
  }
  out.background = fit.used > 0 ? level / fit.used : background;
  out.inliers = fit.used;
  const double fraction = static_cast<double>(fit.used) / rays;
  const double q = fraction / (1.0 + (fit.rms / 0.5) * (fit.rms / 0.5));
  out.quality = std::clamp(q, 0.0, 1.0);
  out.valid = r >= config_.min_radius_px && r <= config_.max_radius_px &&
              out.quality >= config_.min_quality;
}

}  // namespace tweezers::tracker
