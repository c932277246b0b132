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
constexpr double kFineRange = 2.0;  // edge search half-range of a fine round [px]
constexpr double kFineStep = 0.5;
constexpr double kCoarseStep = 1.0;
// How far (in bright_delta) the level outside the edge may be from the frame's background.
constexpr double kOutsideTolerance = 0.75;

// Walks from (x, y) along (dx, dy) in whole pixels while the level is >= thr, at most
// max_steps; the edge is interpolated between the last pixel above and the first below.
// False when the walk leaves the image or does not end within max_steps.
bool chord_end(const ImageView& img, int x, int y, int dx, int dy, int max_steps, double thr,
               double& edge) noexcept {
  double inside = img.at(x, y);
  for (int k = 1; k <= max_steps; ++k) {
    const int px = x + k * dx, py = y + k * dy;
    if (px < 0 || py < 0 || px >= img.width || py >= img.height) return false;
    const double v = img.at(px, py);
    if (v < thr) {
      edge = (k - 1) + (inside - thr) / (inside - v);
      return true;
    }
    inside = v;
  }
  return false;
}

// Midpoint and length of the chord through (x, y) along (dx, dy), in pixels along it.
bool chord(const ImageView& img, int x, int y, int dx, int dy, int max_steps, double thr,
           double& mid, double& length) noexcept {
  if (img.at(x, y) < thr) return false;
  double plus = 0, minus = 0;
  if (!chord_end(img, x, y, dx, dy, max_steps, thr, plus) ||
      !chord_end(img, x, y, -dx, -dy, max_steps, thr, minus))
    return false;
  mid = 0.5 * (plus - minus);
  length = plus + minus;
  return true;
}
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
  // Motion blur spreads each edge over the disc's travel along the ray: the levels either
  // side are read past that ramp (half the travel beyond where they are read unblurred),
  // else the half-way level sits on the ramp and the shading's asymmetry (the lit limb)
  // moves the edges by its share of the ramp's length. Past half the radius the disc is a
  // streak, not a disc. Each ray samples only as far as its own share of the blur needs.
  const double blur_half =
      local_threshold ? std::min(0.5 * r, 0.5 * std::sqrt(blur_x_ * blur_x_ + blur_y_ * blur_y_))
                      : 0.0;
  const double fixed_thr = background + 0.5 * bright_delta_;
  double* p = profile_.data();
  int found = 0;
  for (std::size_t k = 0; k < cos_.size(); ++k) {
    use_[k] = false;
    const double c = cos_[k], s = sin_[k];
    const double h = std::min(blur_half, 0.5 * std::abs(c * blur_x_ + s * blur_y_));
    const double t0 = std::max(0.5, r - range - kInsideFar - h);
    const double t1 = r + range + kOutsideFar + h;
    const int n = std::min(kMaxSamples, static_cast<int>((t1 - t0) / step) + 1);
    const double tn = t0 + (n - 1) * step;
    auto index_of = [&](double t) { return round_to_int((t - t0) / step); };
    // The image is convex: both ends inside means every sample is.
    if (!img.contains(cx + c * t0, cy + s * t0) || !img.contains(cx + c * tn, cy + s * tn))
      continue;
    sample_line_inside(img, cx + c * t0, cy + s * t0, c * step, s * step, n, p);
    // Walk in from the outside: the disc's interior shading cannot fake an edge there.
    // The first threshold sits above this ray's own far outside level, which may be the
    // table rather than the backdrop.
    double far = 0;
    mean_range(p, n, n - 3, n - 1, far);
    const double first_thr = std::max(fixed_thr, far + 0.5 * bright_delta_);
    if (p[n - 1] >= first_thr) continue;
    double pos = 0;
    if (!find_crossing(p, n, n - 1, -1, first_thr, pos)) continue;
    double outside = background;
    if (local_threshold) {
      // Levels read relative to the edge just found, not to the predicted radius, so an
      // off-centre prediction does not put them on the edge's ramp.
      const double te = t0 + pos * step;
      double inside = 0;
      if (!mean_range(p, n, index_of(te - kInsideFar - h), index_of(te - kInsideNear - h),
                      inside) ||
          !mean_range(p, n, index_of(te + kOutsideNear + h), index_of(te + kOutsideFar + h),
                      outside))
        continue;
      // Occluded (the tweezers outside the edge) or not the disc's edge at all; the table
      // (a little darker or brighter than the backdrop) is a valid outside.
      if (std::abs(outside - background) > kOutsideTolerance * bright_delta_) continue;
      if (inside - outside < 0.5 * bright_delta_) continue;
      const int from = std::min(n - 1, index_of(te + kOutsideNear + h));
      if (!find_crossing(p, n, from, -1, 0.5 * (inside + outside), pos)) continue;
    }
    const double t = t0 + pos * step;
    if (t < r - range || t > r + range) continue;
    ex_[k] = cx + c * t;
    ey_[k] = cy + s * t;
    outside_[k] = outside;
    use_[k] = true;
    ++found;
  }
  return found;
}

bool TargetRefiner::centre_on_chords(const ImageView& img, double x0, double y0, double background,
                                     double& cx, double& cy, double& r) const noexcept {
  // Every chord's midpoint lies on the perpendicular through the centre: a row through
  // the coarse centre gives x, the column through that x gives y and the diameter, and a
  // row through that y checks it (a disc cut by the tweezers or merged with a neighbour
  // gives chords that disagree, and the caller falls back to its coarse round).
  const double thr = background + 0.5 * bright_delta_;
  const int max_steps = static_cast<int>(2.0 * config_.max_radius_px) + 2;
  auto px = [&](double v, int size) { return std::clamp(static_cast<int>(v + 0.5), 0, size - 1); };
  int x = px(x0, img.width), y = px(y0, img.height);
  double mid = 0, across = 0, down = 0;
  if (!chord(img, x, y, 1, 0, max_steps, thr, mid, across)) return false;
  const double mx = x + mid;
  x = px(mx, img.width);
  if (!chord(img, x, y, 0, 1, max_steps, thr, mid, down)) return false;
  const double my = y + mid;
  y = px(my, img.height);
  if (!chord(img, x, y, 1, 0, max_steps, thr, mid, across)) return false;
  // Both chords now pass within half a pixel of the centre: both are diameters.
  if (std::abs(across - down) > kFineRange) return false;
  cx = x + mid;
  cy = my;
  r = 0.25 * (across + down);
  return r >= config_.min_radius_px && r <= config_.max_radius_px;
}

void TargetRefiner::measure(const ImageView& img, double x0, double y0, double r0,
                            double background, bool predicted, TargetMeasurement& out) noexcept {
  out = TargetMeasurement{};
  const int rays = config_.rays;
  const int min_points = std::max(5, static_cast<int>(config_.min_inlier_fraction * rays));
  double cx = x0, cy = y0, r = std::clamp(r0, config_.min_radius_px, config_.max_radius_px);
  CircleFit fit;
  // One round of searches with each ray's own half-way level around the fitted edge.
  auto round = [&](double range, double step, bool local_threshold) {
    const int found = search(img, cx, cy, r, range, step, background, local_threshold);
    if (found < min_points) return false;
    fit = fit_circle(ex_.data(), ey_.data(), use_.get(), residual_.data(), rays, 0.3);
    if (!fit.ok || fit.used < min_points) return false;
    if (fit.r < 0.5 * config_.min_radius_px || fit.r > 1.5 * config_.max_radius_px) return false;
    cx = fit.cx;
    cy = fit.cy;
    r = fit.r;
    return true;
  };
  // Tracking: a prediction within a pixel or so needs one fine round, and so does a coarse
  // position centred on the disc's chords. Otherwise (or when that fails) a coarse round
  // with a fixed threshold first brings the centre there.
  bool centred = predicted;
  if (!predicted) centred = centre_on_chords(img, x0, y0, background, cx, cy, r);
  const bool tracked = centred && round(kFineRange, kFineStep, true);
  if (!tracked) {
    cx = x0;
    cy = y0;
    r = std::clamp(r0, config_.min_radius_px, config_.max_radius_px);
    if (!round(config_.search_px, kCoarseStep, false)) return;
    if (!round(kFineRange, kFineStep, true)) return;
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
