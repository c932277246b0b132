#include "services/tracker/tip.hpp"

#include <algorithm>
#include <cmath>

#include "services/tracker/fit.hpp"

namespace tweezers::tracker {
namespace {
constexpr double kSectionStep = 0.5;
constexpr double kAxialStep = 0.25;
// Levels are read between these distances from an edge: past the anti-aliasing ramp.
constexpr double kLevelNear = 1.5;
constexpr double kLevelFar = 3.0;
constexpr int kMaxSamples = 1024;
// Cross-sections behind the end that measure the point's taper.
constexpr int kEndSections = 32;
constexpr double kEndFirst = 0.5;
constexpr double kEndSpacing = 0.25;
constexpr double kEndMinWidth = 1.2;  // narrower sections are mostly noise
constexpr double kEndMaxRms = 0.15;
// Sections wider than this share of the shaft are on (or near) the point's shoulder.
constexpr double kShoulderFraction = 0.85;
// Width lost per px of length to count as a point (a half-angle of 3 degrees); a blunt end
// keeps its width up to the crossing.
constexpr double kEndMinTaper = 0.1;
// A thin point fades long before its apex: its crossing lies about 1 px of width behind it.
constexpr double kEndMaxShift = 8.0;
// How fast the learnt taper follows each frame's once it has seen ~10 (a running mean).
constexpr double kTaperGain = 0.1;
// A point is narrow: its cross-sections need not reach as far as the shaft's.
constexpr double kEndHalfWidth = 8.0;
// The area width sums this far past each half-way crossing (the ramp of an edge).
constexpr double kAreaMargin = 1.5;
constexpr double kInsideMinWidth = 3.0;
// The half-way crossing of a blunt end: noise over the edge's slope, about a tenth of a px.
constexpr double kBluntEndSd = 0.1;

// Crossing from `from` in direction dir, refined with the level measured just beyond it,
// so the threshold is half-way between the dark inside and whatever lies outside.
bool refined_crossing(const double* p, int n, int from, int dir, double step, double inside,
                      double guess_outside, double& pos, double* outside_out = nullptr) {
  if (!find_crossing(p, n, from, dir, 0.5 * (inside + guess_outside), pos)) return false;
  const int near = round_to_int(pos + dir * kLevelNear / step);
  const int far = round_to_int(pos + dir * kLevelFar / step);
  double outside = 0;
  if (!mean_range(p, n, std::min(near, far), std::max(near, far), outside)) return false;
  if (outside - inside < 0.25 * (guess_outside - inside)) return false;
  if (outside_out != nullptr) *outside_out = outside;
  return find_crossing(p, n, from, dir, 0.5 * (inside + outside), pos);
}
}  // namespace

TipRefiner::TipRefiner(const TipConfig& config, double dark_delta)
    : config_(config), dark_delta_(dark_delta) {
  profile_.resize(kMaxSamples);
  const auto n = static_cast<std::size_t>(config_.sections);
  mx_.resize(n);
  my_.resize(n);
  dist_.resize(n);
  width_.resize(n);
  use_ = std::make_unique<bool[]>(n);
  end_s_.resize(kEndSections);
  end_w_.resize(kEndSections);
  end_area_.resize(kEndSections);
}

bool TipRefiner::section(const ImageView& img, double cx, double cy, double nx, double ny,
                         double half_width, double background, double dark, double& mid_x,
                         double& mid_y, double& width, AreaSums* area) noexcept {
  const double h = half_width;
  const int n = std::min(kMaxSamples, static_cast<int>(2.0 * h / kSectionStep) + 1);
  double* p = profile_.data();
  // The image is convex: both ends inside means every sample is.
  const double xa = cx - nx * h, ya = cy - ny * h;
  const double tn = -h + (n - 1) * kSectionStep;
  if (!img.contains(xa, ya) || !img.contains(cx + nx * tn, cy + ny * tn)) return false;
  sample_line_inside(img, xa, ya, nx * kSectionStep, ny * kSectionStep, n, p);
  const int kmin = static_cast<int>(std::min_element(p, p + n) - p);
  if (p[kmin] > 0.5 * (dark + background)) return false;
  double l = 0, r = 0, out_l = background, out_r = background;
  if (!refined_crossing(p, n, kmin, -1, kSectionStep, dark, background, l, &out_l) ||
      !refined_crossing(p, n, kmin, +1, kSectionStep, dark, background, r, &out_r))
    return false;
  width = (r - l) * kSectionStep;
  if (width < 1.0) return false;
  if (area != nullptr) {
    // The samples over the run plus the anti-aliasing ramps, and the levels just outside:
    // the caller weighs them against one background level for all its sections.
    const int margin = round_to_int(kAreaMargin / kSectionStep);
    const int j0 = std::max(0, static_cast<int>(std::floor(l)) - margin);
    const int j1 = std::min(n - 1, static_cast<int>(std::ceil(r)) + margin);
    double sum = 0;
    for (int j = j0; j <= j1; ++j) sum += p[j];
    area->n = j1 - j0 + 1;
    area->sum = sum;
    area->outside = 0.5 * (out_l + out_r);
  }
  const double t_mid = -h + 0.5 * (l + r) * kSectionStep;
  mid_x = cx + nx * t_mid;
  mid_y = cy + ny * t_mid;
  return true;
}

double TipRefiner::pointed_end(const ImageView& img, double ox, double oy, double dx, double dy,
                               double s_cross, double shaft, double background,
                               double dark) noexcept {
  // The half-way crossing on the midline is the end of a blunt silhouette, but a pointed
  // one is thinner than a pixel near its apex and fades before it ends (by ~0.5-1 px).
  // Where the widths behind the crossing shrink linearly (a point), the apex is where
  // they extrapolate to zero.
  const double nx = -dy;
  const double ny = dx;
  int found = 0;
  double outside = 0;
  // 8 px behind the crossing, which a thin point needs; a short point's shoulder breaks
  // the line there and the farthest sections are dropped (below).
  const int sections = kEndSections;
  // Motion along the axis during the exposure rounds the point over half its travel on
  // either side of the apex: behind that the widths are still the taper's line.
  const double blur = std::min(kEndMaxShift, 0.5 * std::abs(blur_x_ * dx + blur_y_ * dy));
  for (int i = 0; i < sections; ++i) {
    const double s = s_cross - kEndFirst - blur - i * kEndSpacing;
    double mx = 0, my = 0, w = 0;
    AreaSums& a = end_area_[static_cast<std::size_t>(found)];
    if (!section(img, ox + dx * s, oy + dy * s, nx, ny, kEndHalfWidth, background, dark, mx, my, w,
                 &a))
      continue;
    end_s_[static_cast<std::size_t>(found)] = s;
    outside += a.outside;
    ++found;
  }
  if (found == 0) return s_cross;
  // The dark area across each section: unlike the crossings, unbiased however narrow the
  // strip (a strip under ~3 px never reaches full darkness between bilinear samples).
  // Against one outside level for all sections: each section's own, from a few noisy
  // samples, would move its width by a tenth of a pixel.
  outside /= found;
  if (outside - dark < 1.0) return s_cross;
  int m = 0;
  for (int i = 0; i < found; ++i) {
    const AreaSums& a = end_area_[static_cast<std::size_t>(i)];
    const double w = kSectionStep * (a.n * outside - a.sum) / (outside - dark);
    // A short point's shoulder, rounded by the optics, is not on the taper's line.
    if (w < kEndMinWidth || w > kShoulderFraction * shaft) continue;
    end_s_[static_cast<std::size_t>(m)] = end_s_[static_cast<std::size_t>(i)];
    end_w_[static_cast<std::size_t>(m)] = w;
    ++m;
  }
  while (m >= 3) {
    // w = a + b s by least squares.
    double ss = 0, sw = 0, sss = 0, ssw = 0;
    for (int i = 0; i < m; ++i) {
      const double s = end_s_[static_cast<std::size_t>(i)];
      const double w = end_w_[static_cast<std::size_t>(i)];
      ss += s;
      sw += w;
      sss += s * s;
      ssw += s * w;
    }
    const double det = m * sss - ss * ss;
    if (std::abs(det) < 1e-9) break;
    const double b = (m * ssw - ss * sw) / det;
    const double a = (sw - b * ss) / m;
    double rss = 0;
    for (int i = 0; i < m; ++i) {
      const double r =
          end_w_[static_cast<std::size_t>(i)] - a - b * end_s_[static_cast<std::size_t>(i)];
      rss += r * r;
    }
    // Sections behind the point's shoulder break the line: drop the farthest and refit.
    if (std::sqrt(rss / m) > kEndMaxRms) {
      --m;
      continue;
    }
    if (-b < kEndMinTaper) break;  // not pointed: the crossing is the end
    if (-a / b < s_cross - 0.5 || -a / b > s_cross + kEndMaxShift) break;
    // The taper is the tweezers' own and changes slowly with the view, while one frame's
    // slope is noisy (a 5 % error moves the apex by ~0.2 px): the line through this frame's
    // widths has the slope learnt over the track's frames.
    // The mean of the frames' slopes while they are few, then a running mean over ~10.
    ++tapers_;
    const double gain = std::max(kTaperGain, 1.0 / tapers_);
    taper_ = taper_ > 0.0 ? (1.0 - gain) * taper_ + gain * -b : -b;
    const double mean_s = ss / m;
    const double s_apex = mean_s + (sw / m) / taper_;
    if (s_apex < s_cross - 0.5 || s_apex > s_cross + kEndMaxShift) break;
    // The apex moves by a width error over the slope; the sections overlap (about four
    // per independent one).
    end_sd_ = std::sqrt(rss / m) / taper_ / std::sqrt(0.25 * m);
    return s_apex;
  }
  return s_cross;
}

void TipRefiner::measure(const ImageView& img, double x0, double y0, double ax, double ay,
                         double background, double dark, TipMeasurement& out) noexcept {
  out = TipMeasurement{};
  const double norm = std::hypot(ax, ay);
  if (!(norm > 0.0)) return;
  ax /= norm;
  ay /= norm;
  const double nx = -ay;
  const double ny = ax;
  const int sections = config_.sections;
  int usable = 0;
  double nearest = 1e300;
  double shaft = 0.0;  // the widest section: the shaft's width, or the point's far back
  for (int j = 0; j < sections; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double d = config_.section_start_px + j * config_.section_spacing_px;
    dist_[k] = d;
    use_[k] = section(img, x0 - ax * d, y0 - ay * d, nx, ny, config_.half_width_px, background,
                      dark, mx_[k], my_[k], width_[k]);
    if (use_[k]) {
      ++usable;
      // The midline profile starts inside the silhouette: at the nearest section wide
      // enough for its midline to be fully dark (a prediction past the tip makes the
      // first sections cut the thin point).
      shaft = std::max(shaft, width_[k]);
      if (d < nearest && width_[k] >= kInsideMinWidth) {
        nearest = d;
        out.width = width_[k];
      }
    }
  }
  if (usable < 3 || nearest > 1e299) return;
  const LineFit line = fit_line(mx_.data(), my_.data(), use_.get(), sections);
  if (!line.ok) return;
  double dx = line.dx, dy = line.dy;
  if (dx * ax + dy * ay < 0.0) {
    dx = -dx;
    dy = -dy;
  }
  // The midline must agree roughly with the predicted axis (cos 30 deg), or the sections
  // did not cut the tweezers.
  if (dx * ax + dy * ay < 0.866) return;

  // The profile along the midline, from the nearest usable section (inside the
  // silhouette) out past the predicted tip.
  const double s_along = (x0 - line.px) * dx + (y0 - line.py) * dy;
  const double ox = line.px + dx * s_along;
  const double oy = line.py + dy * s_along;
  const double s0 = -nearest;
  const double s1 = config_.search_px;
  const int n = std::min(kMaxSamples, static_cast<int>((s1 - s0) / kAxialStep) + 1);
  double* p = profile_.data();
  int valid_n = 0;
  for (int j = 0; j < n; ++j) {
    const double s = s0 + j * kAxialStep;
    if (!sample_bilinear(img, ox + dx * s, oy + dy * s, p[j])) break;
    valid_n = j + 1;
  }
  if (valid_n < 8) return;
  double inside = 0;
  if (!mean_range(p, valid_n, 0, static_cast<int>(1.0 / kAxialStep), inside)) return;
  if (inside > 0.5 * (dark + background)) return;
  double pos = 0;
  if (!refined_crossing(p, valid_n, 0, +1, kAxialStep, inside, background, pos)) return;
  // Re-read the inside level just behind the end: a narrow tip is not fully dark.
  const int near = round_to_int(pos - kLevelNear / kAxialStep);
  const int far = round_to_int(pos - kLevelFar / kAxialStep);
  double local_inside = inside;
  if (mean_range(p, valid_n, far, near, local_inside) && local_inside < inside + dark_delta_) {
    double refined = 0;
    if (refined_crossing(p, valid_n, 0, +1, kAxialStep, local_inside, background, refined))
      pos = refined;
  }
  const double s_cross = s0 + pos * kAxialStep;
  end_sd_ = kBluntEndSd;
  const double s_tip = pointed_end(img, ox, oy, dx, dy, s_cross, shaft, background, dark);
  out.x = ox + dx * s_tip;
  out.y = oy + dy * s_tip;
  out.axis_x = dx;
  out.axis_y = dy;
  const double contrast = std::clamp((background - inside) / (2.0 * dark_delta_), 0.0, 1.0);
  out.quality = static_cast<double>(usable) / sections * contrast;
  // Across the axis: the midline's scatter over the sections; along it: the end's.
  const double across = line.rms / std::sqrt(static_cast<double>(usable));
  out.sd = std::sqrt(0.5 * (across * across + end_sd_ * end_sd_));
  out.valid = out.quality >= config_.min_quality;
}

}  // namespace tweezers::tracker
