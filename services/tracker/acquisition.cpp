#include "services/tracker/acquisition.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tweezers::tracker {
namespace {

constexpr std::uint8_t kNone = 0;
constexpr std::uint8_t kBright = 1;
constexpr std::uint8_t kDark = 2;

// Unit vector pointing away from the border the tweezers enter from.
void away_from(Side side, double& x, double& y) {
  switch (side) {
    case Side::kLeft:
      x = 1;
      y = 0;
      break;
    case Side::kRight:
      x = -1;
      y = 0;
      break;
    case Side::kTop:
      x = 0;
      y = 1;
      break;
    case Side::kBottom:
      x = 0;
      y = -1;
      break;
  }
}

}  // namespace

Acquirer::Acquirer(const AcquisitionConfig& acq, const TargetConfig& target, const TipConfig& tip,
                   int max_width, int max_height)
    : acq_(acq), target_(target), tip_(tip) {
  const int s = acq_.subsample;
  grid_w_ = (max_width - 1) / s + 1;
  grid_h_ = (max_height - 1) / s + 1;
  const auto cells = static_cast<std::size_t>(grid_w_) * static_cast<std::size_t>(grid_h_);
  cls_.assign(cells, kNone);
  parent_.assign(cells, -1);
  blobs_.resize(kMaxBlobs);
  histogram_.assign(256, 0);
}

double Acquirer::estimate_background(const ImageView& img) noexcept {
  // A coarser scan than the labelling one is enough for the mode of a mostly uniform
  // background, and the labelling thresholds need it before the labelling starts.
  std::fill(histogram_.begin(), histogram_.end(), 0U);
  const int s = acq_.subsample * 2;
  for (int y = s / 2; y < img.height; y += s) {
    const std::uint8_t* row = img.data + static_cast<std::ptrdiff_t>(y) * img.stride;
    for (int x = s / 2; x < img.width; x += s) ++histogram_[row[x]];
  }
  // The mode of a histogram smoothed over 5 levels, so sensor noise does not split it.
  std::uint32_t best = 0;
  int best_level = 0;
  std::uint32_t window = 0;
  for (int i = 0; i < 5 && i < 256; ++i) window += histogram_[static_cast<std::size_t>(i)];
  for (int c = 2; c < 254; ++c) {
    if (window > best) {
      best = window;
      best_level = c;
    }
    window += histogram_[static_cast<std::size_t>(c + 3)];
    window -= histogram_[static_cast<std::size_t>(c - 2)];
  }
  // Refine to a fractional level with the mean over the winning window.
  double sum = 0.0;
  double n = 0.0;
  for (int i = best_level - 2; i <= best_level + 2; ++i) {
    const double h = histogram_[static_cast<std::size_t>(i)];
    sum += h * i;
    n += h;
  }
  return n > 0.0 ? sum / n : static_cast<double>(best_level);
}

int Acquirer::find(int i) noexcept {
  while (parent_[static_cast<std::size_t>(i)] >= 0) {
    const int p = parent_[static_cast<std::size_t>(i)];
    const int gp = parent_[static_cast<std::size_t>(p)];
    if (gp >= 0) parent_[static_cast<std::size_t>(i)] = gp;
    i = p;
  }
  return i;
}

void Acquirer::unite(int a, int b) noexcept {
  const int ra = find(a);
  const int rb = find(b);
  if (ra == rb) return;
  // Linking the later root to the earlier keeps roots at a blob's first scanned sample.
  if (ra < rb) {
    parent_[static_cast<std::size_t>(rb)] = ra;
  } else {
    parent_[static_cast<std::size_t>(ra)] = rb;
  }
}

void Acquirer::run(const ImageView& img, AcquisitionResult& out) noexcept {
  out = AcquisitionResult{};
  const int s = acq_.subsample;
  const int gw = (img.width - 1) / s + 1;
  const int gh = (img.height - 1) / s + 1;
  if (img.data == nullptr || img.width < 2 || img.height < 2 || gw > grid_w_ || gh > grid_h_)
    return;
  const double bg = estimate_background(img);
  out.background = bg;
  const double bright_thr = bg + acq_.bright_delta;
  const double dark_thr = bg - acq_.dark_delta;

  // Pass 1: classify each scan sample and join it to same-class neighbours left and above.
  for (int gy = 0; gy < gh; ++gy) {
    const std::uint8_t* row = img.data + static_cast<std::ptrdiff_t>(gy * s) * img.stride;
    const int base = gy * gw;
    for (int gx = 0; gx < gw; ++gx) {
      const double v = row[gx * s];
      const std::uint8_t c = v > bright_thr ? kBright : (v < dark_thr ? kDark : kNone);
      const int i = base + gx;
      cls_[static_cast<std::size_t>(i)] = c;
      parent_[static_cast<std::size_t>(i)] = -1;
      if (c == kNone) continue;
      if (gx > 0 && cls_[static_cast<std::size_t>(i - 1)] == c) unite(i, i - 1);
      if (gy > 0 && cls_[static_cast<std::size_t>(i - gw)] == c) unite(i, i - gw);
    }
  }

  // Pass 2: number the roots and accumulate each blob's moments.
  int blobs = 0;
  for (int gy = 0; gy < gh; ++gy) {
    const std::uint8_t* row = img.data + static_cast<std::ptrdiff_t>(gy * s) * img.stride;
    for (int gx = 0; gx < gw; ++gx) {
      const int i = gy * gw + gx;
      const std::uint8_t c = cls_[static_cast<std::size_t>(i)];
      if (c == kNone) continue;
      const int r = find(i);
      int id = parent_[static_cast<std::size_t>(r)];
      if (id == -1) {
        if (static_cast<std::size_t>(blobs) >= kMaxBlobs) {
          out.overflow = true;
          continue;
        }
        id = -(blobs + 2);
        parent_[static_cast<std::size_t>(r)] = id;
        Blob& b = blobs_[static_cast<std::size_t>(blobs)];
        b = Blob{};
        b.cls = c;
        b.root = r;
        b.min_x = b.max_x = gx;
        b.min_y = b.max_y = gy;
        ++blobs;
      }
      Blob& b = blobs_[static_cast<std::size_t>(-id - 2)];
      const double x = gx * s;
      const double y = gy * s;
      ++b.n;
      b.sx += x;
      b.sy += y;
      b.sxx += x * x;
      b.sxy += x * y;
      b.syy += y * y;
      b.sgrey += row[gx * s];
      b.min_x = std::min(b.min_x, gx);
      b.max_x = std::max(b.max_x, gx);
      b.min_y = std::min(b.min_y, gy);
      b.max_y = std::max(b.max_y, gy);
    }
  }
  pick_target(img, blobs, out);
  pick_tweezers(img, blobs, out);
}

void Acquirer::pick_target(const ImageView& /*img*/, int blobs,
                           AcquisitionResult& out) const noexcept {
  const double s = acq_.subsample;
  int best = -1;
  for (int k = 0; k < blobs; ++k) {
    const Blob& b = blobs_[static_cast<std::size_t>(k)];
    if (b.cls != kBright || b.n < acq_.min_target_samples) continue;
    const double radius = s * std::sqrt(b.n / std::numbers::pi);
    // Generous bounds: the scan's area estimate is coarse, the refinement checks again.
    if (radius < 0.6 * target_.min_radius_px || radius > 1.4 * target_.max_radius_px) continue;
    // A disc fills pi/4 of its bounding box; a streak or a table edge fills much less
    // or much more unevenly.
    const double bw = (b.max_x - b.min_x + 1);
    const double bh = (b.max_y - b.min_y + 1);
    const double fill = b.n / (bw * bh);
    const double aspect = std::max(bw, bh) / std::min(bw, bh);
    if (fill < 0.45 || aspect > 2.5) continue;
    if (best < 0 || b.n > blobs_[static_cast<std::size_t>(best)].n) best = k;
  }
  if (best < 0) return;
  const Blob& b = blobs_[static_cast<std::size_t>(best)];
  out.target.found = true;
  out.target.x = b.sx / b.n;
  out.target.y = b.sy / b.n;
  out.target.radius = s * std::sqrt(b.n / std::numbers::pi);
  out.target.level = b.sgrey / b.n;
}

void Acquirer::pick_tweezers(const ImageView& img, int blobs, AcquisitionResult& out) noexcept {
  int best = -1;
  for (int k = 0; k < blobs; ++k) {
    const Blob& b = blobs_[static_cast<std::size_t>(k)];
    if (b.cls != kDark || b.n < acq_.min_tip_samples) continue;
    if (best < 0 || b.n > blobs_[static_cast<std::size_t>(best)].n) best = k;
  }
  if (best < 0) return;
  const Blob& b = blobs_[static_cast<std::size_t>(best)];
  const double mx = b.sx / b.n;
  const double my = b.sy / b.n;
  const double cxx = b.sxx / b.n - mx * mx;
  const double cxy = b.sxy / b.n - mx * my;
  const double cyy = b.syy / b.n - my * my;
  // Principal axis of the blob's second moments.
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  double ax = std::cos(angle);
  double ay = std::sin(angle);
  double wx = 0;
  double wy = 0;
  away_from(tip_.from, wx, wy);
  if (ax * wx + ay * wy < 0.0) {
    ax = -ax;
    ay = -ay;
  }
  // Pass 3, over the blob's bounding box only: the member sample farthest along the axis.
  const int s = acq_.subsample;
  const int gw = (img.width - 1) / s + 1;
  const int root_id = -(best + 2);
  double best_proj = -1e300;
  for (int gy = b.min_y; gy <= b.max_y; ++gy) {
    for (int gx = b.min_x; gx <= b.max_x; ++gx) {
      const int i = gy * gw + gx;
      if (cls_[static_cast<std::size_t>(i)] != kDark) continue;
      if (parent_[static_cast<std::size_t>(find(i))] != root_id) continue;
      const double proj = (gx * s - mx) * ax + (gy * s - my) * ay;
      if (proj > best_proj) {
        best_proj = proj;
        out.tweezers.tip_x = gx * s;
        out.tweezers.tip_y = gy * s;
      }
    }
  }
  out.tweezers.found = true;
  out.tweezers.axis_x = ax;
  out.tweezers.axis_y = ay;
  out.tweezers.level = b.sgrey / b.n;
}

}  // namespace tweezers::tracker
