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
// The span of the sections: the length over which the point widens by this much, within
// these bounds (a 40-degree point widens by it in 1.2 px, a 5-degree one in 23 px).
constexpr double kEndSpanWidth = 4.0;
constexpr double kEndMinLength = 8.0;
constexpr double kEndMaxLength = 24.0;
// Sections closer than about a px share most of their pixels (bilinear samples).
constexpr double kEndIndependent = 0.25;
constexpr double kEndMinSpacing = 0.5;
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
// A point is narrow: its cross-sections need not reach as far as the shaft's, only the
// levels a few px past its expected edges (kLevelFar, the area's margin, the midline's
// error).
constexpr double kEndHalfWidth = 8.0;
constexpr double kEndHalfMargin = 4.5;
// The area width sums this far past each half-way crossing (the ramp of an edge).
constexpr double kAreaMargin = 1.5;
constexpr double kInsideMinWidth = 3.0;
// A tracked section reaches this far past the edges it had in the last frame: the outside
// levels (kLevelFar) and the section's motion across the axis.
constexpr double kSectionMargin = 5.0;
// A tracked tip's axial profile ends this far past the prediction: the crossing lies
// behind it, and its outside level kLevelFar past that.
constexpr double kTrackedReach = 8.0;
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

// w = a + b s by least squares over m sections, with the means and the rms residual.
struct WidthLine {
  double a = 0.0, b = 0.0, mean_s = 0.0, mean_w = 0.0, rms = 0.0;
};
bool fit_width_line(const double* s, const double* w, int m, WidthLine& out) noexcept {
  double ss = 0, sw = 0, sss = 0, ssw = 0;
  for (int i = 0; i < m; ++i) {
    ss += s[i];
    sw += w[i];
    sss += s[i] * s[i];
    ssw += s[i] * w[i];
  }
  const double det = m * sss - ss * ss;
  if (m < 2 || std::abs(det) < 1e-9) return false;
  out.b = (m * ssw - ss * sw) / det;
  out.a = (sw - out.b * ss) / m;
  out.mean_s = ss / m;
  out.mean_w = sw / m;
  double rss = 0;
  for (int i = 0; i < m; ++i) {
    const double r = w[i] - out.a - out.b * s[i];
    rss += r * r;
  }
  out.rms = std::sqrt(rss / m);
  return true;
}

// Width gained per px behind the tip by the sections narrower than max_width (on the
// point, not its shoulder), by least squares: the point's taper, roughly (crossing widths
// of thin strips are short), before a track has learnt it. 0 with fewer than two.
double rough_taper(const double* d, const double* w, const bool* use, int n,
                   double max_width) noexcept {
  double sd = 0, sw = 0, sdd = 0, sdw = 0;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (!use[i] || w[i] > max_width) continue;
    sd += d[i];
    sw += w[i];
    sdd += d[i] * d[i];
    sdw += d[i] * w[i];
    ++m;
  }
  const double det = m * sdd - sd * sd;
  if (m < 2 || !(det > 1e-9)) return 0.0;
  return std::max(0.0, (m * sdw - sd * sw) / det);
}

// The midline's direction (dx, dy), turned along the predicted unit axis (ax, ay); false
// when they disagree by more than 30 deg (the sections did not cut the tweezers).
bool turn_along(double ax, double ay, double& dx, double& dy) noexcept {
  if (dx * ax + dy * ay < 0.0) {
    dx = -dx;
    dy = -dy;
  }
  return !(dx * ax + dy * ay < 0.866);
}

// p[j] = the image at (ox, oy) + (s0 + j kAxialStep) (dx, dy); returns how many lie in it.
int sample_profile(const ImageView& img, double ox, double oy, double dx, double dy, double s0,
                   int n, double* p) noexcept {
  const double s_last = s0 + (n - 1) * kAxialStep;
  if (img.contains(ox + dx * s0, oy + dy * s0) &&
      img.contains(ox + dx * s_last, oy + dy * s_last)) {
    sample_line_inside(img, ox + dx * s0, oy + dy * s0, dx * kAxialStep, dy * kAxialStep, n, p);
    return n;
  }
  for (int j = 0; j < n; ++j) {
    const double s = s0 + j * kAxialStep;
    if (!sample_bilinear(img, ox + dx * s, oy + dy * s, p[j])) return j;
  }
  return n;
}

// Where the profile p[0..n) leaves the silhouette, in samples (false: it does not).
bool end_crossing(const double* p, int n, double inside, double background, double dark_delta,
                  double& pos) noexcept {
  if (!refined_crossing(p, n, 0, +1, kAxialStep, inside, background, pos)) return false;
  // Re-read the inside level just behind the end: a narrow tip is not fully dark.
  const int near = round_to_int(pos - kLevelNear / kAxialStep);
  const int far = round_to_int(pos - kLevelFar / kAxialStep);
  double local_inside = inside;
  if (mean_range(p, n, far, near, local_inside) && local_inside < inside + dark_delta) {
    double refined = 0;
    if (refined_crossing(p, n, 0, +1, kAxialStep, local_inside, background, refined)) pos = refined;
  }
  return true;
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
  last_width_.assign(n, 0.0);
  use_ = std::make_unique<bool[]>(n);
  end_s_.resize(kEndSections);
  end_w_.resize(kEndSections);
  end_area_.resize(kEndSections);
  sel_s_.resize(kEndSections);
  sel_w_.resize(kEndSections);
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

int TipRefiner::end_widths(const ImageView& img, double ox, double oy, double dx, double dy,
                           double s_cross, double shaft, double taper, double background,
                           double dark) noexcept {
  const double nx = -dy;
  const double ny = dx;
  // The sections span the length over which the point widens by kEndSpanWidth: a thin
  // point's widths change little per px, and over a short span its slope, and with it the
  // apex, was lost in their noise. A short point's shoulder breaks the line beyond it and
  // the farthest sections are dropped (fit_apex).
  const double length =
      taper > 0.0 ? std::clamp(kEndSpanWidth / taper, kEndMinLength, kEndMaxLength) : kEndMinLength;
  // At least kEndMinSpacing apart (closer ones share most of their pixels), at most
  // kEndSections of them.
  const double spacing = std::max(kEndMinSpacing, length / kEndSections);
  const int sections = std::min(kEndSections, static_cast<int>(length / spacing + 0.5));
  // Motion along the axis during the exposure rounds the point over half its travel on
  // either side of the apex: behind that the widths are still the taper's line.
  const double blur = std::min(kEndMaxShift, 0.5 * std::abs(blur_x_ * dx + blur_y_ * dy));
  int found = 0;
  double outside = 0;
  for (int i = 0; i < sections; ++i) {
    const double d = kEndFirst + i * spacing;
    const double s = s_cross - blur - d;
    // Each section reaches the levels a few px past the width expected there, not the
    // shaft's: a point is narrow.
    const double half = taper > 0.0
                            ? std::min(kEndHalfWidth, 0.5 * (1.0 + taper * d) + kEndHalfMargin)
                            : kEndHalfWidth;
    double mx = 0, my = 0, w = 0;
    AreaSums& a = end_area_[static_cast<std::size_t>(found)];
    if (!section(img, ox + dx * s, oy + dy * s, nx, ny, half, background, dark, mx, my, w, &a))
      continue;
    end_s_[static_cast<std::size_t>(found)] = s;
    outside += a.outside;
    ++found;
  }
  if (found == 0) return 0;
  // The dark area across each section: unlike the crossings, unbiased however narrow the
  // strip (a strip under ~3 px never reaches full darkness between bilinear samples).
  // Against one outside level for all sections: each section's own, from a few noisy
  // samples, would move its width by a tenth of a pixel.
  outside /= found;
  if (outside - dark < 1.0) return 0;
  for (int i = 0; i < found; ++i) {
    const AreaSums& a = end_area_[static_cast<std::size_t>(i)];
    end_w_[static_cast<std::size_t>(i)] = kSectionStep * (a.n * outside - a.sum) / (outside - dark);
  }
  return select_on_line(found, shaft);
}

int TipRefiner::select_on_line(int found, double shaft) noexcept {
  // Sections narrower than kEndMinWidth are mostly noise, and a short point's shoulder,
  // rounded by the optics, is not on the taper's line.
  int m = 0;
  for (int i = 0; i < found; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (end_w_[k] < kEndMinWidth || end_w_[k] > kShoulderFraction * shaft) continue;
    sel_s_[static_cast<std::size_t>(m)] = end_s_[k];
    sel_w_[static_cast<std::size_t>(m)] = end_w_[k];
    ++m;
  }
  return m;
}

double TipRefiner::fit_apex(int m, double s_cross) noexcept {
  while (m >= 3) {
    WidthLine line;
    if (!fit_width_line(sel_s_.data(), sel_w_.data(), m, line)) break;
    const double a = line.a, b = line.b;
    // Sections behind the point's shoulder break the line: drop the farthest and refit.
    if (line.rms > kEndMaxRms) {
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
    const double s_apex = line.mean_s + line.mean_w / taper_;
    if (s_apex < s_cross - 0.5 || s_apex > s_cross + kEndMaxShift) break;
    // The apex moves by a width error over the slope; neighbouring sections share pixels.
    end_sd_ = line.rms / taper_ / std::sqrt(kEndIndependent * m);
    return s_apex;
  }
  return s_cross;
}

double TipRefiner::pointed_end(const ImageView& img, double ox, double oy, double dx, double dy,
                               double s_cross, double shaft, double taper_guess, double background,
                               double dark) noexcept {
  // The half-way crossing on the midline is the end of a blunt silhouette, but a pointed
  // one is thinner than a pixel near its apex and fades before it ends (by ~0.5-1 px).
  // Where the widths behind the crossing shrink linearly (a point), the apex is where
  // they extrapolate to zero.
  const double taper = taper_ > 0.0 ? taper_ : taper_guess;
  const int m = end_widths(img, ox, oy, dx, dy, s_cross, shaft, taper, background, dark);
  return fit_apex(m, s_cross);
}

void TipRefiner::measure(const ImageView& img, double x0, double y0, double ax, double ay,
                         double background, double dark, bool tracked,
                         TipMeasurement& out) noexcept {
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
    // Tracked, each section sits where it sat in the last frame: it reaches a few px past
    // the width it had there, not the whole configured half-length (and again with that
    // when it fails).
    const double full = config_.half_width_px;
    const double half = tracked && last_width_[k] > 0.0
                            ? std::min(full, std::ceil(last_width_[k] + 2.0 * kSectionMargin) * 0.5)
                            : full;
    const double cx = x0 - ax * d, cy = y0 - ay * d;
    use_[k] = section(img, cx, cy, nx, ny, half, background, dark, mx_[k], my_[k], width_[k]);
    if (!use_[k] && half < full)
      use_[k] = section(img, cx, cy, nx, ny, full, background, dark, mx_[k], my_[k], width_[k]);
    last_width_[k] = use_[k] ? width_[k] : 0.0;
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
  if (!turn_along(ax, ay, dx, dy)) return;

  // The profile along the midline, from the nearest usable section (inside the
  // silhouette) out past the predicted tip.
  const double s_along = (x0 - line.px) * dx + (y0 - line.py) * dy;
  const double ox = line.px + dx * s_along;
  const double oy = line.py + dy * s_along;
  // Tracked, the end is near the prediction (the crossing behind it): the profile ends a
  // few px past it, not at the acquisition's search range.
  const double s0 = -nearest;
  const double s1 = tracked ? std::min(config_.search_px, kTrackedReach) : config_.search_px;
  const int n = std::min(kMaxSamples, static_cast<int>((s1 - s0) / kAxialStep) + 1);
  double* p = profile_.data();
  const int valid_n = sample_profile(img, ox, oy, dx, dy, s0, n, p);
  if (valid_n < 8) return;
  double inside = 0;
  if (!mean_range(p, valid_n, 0, static_cast<int>(1.0 / kAxialStep), inside)) return;
  if (inside > 0.5 * (dark + background)) return;
  double pos = 0;
  if (!end_crossing(p, valid_n, inside, background, dark_delta_, pos)) return;
  const double s_cross = s0 + pos * kAxialStep;
  end_sd_ = kBluntEndSd;
  const double guess =
      rough_taper(dist_.data(), width_.data(), use_.get(), sections, kShoulderFraction * shaft);
  const double s_tip = pointed_end(img, ox, oy, dx, dy, s_cross, shaft, guess, background, dark);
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
