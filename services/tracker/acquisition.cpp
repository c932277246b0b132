#include "services/tracker/acquisition.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "services/tracker/scan_grid.hpp"

namespace tweezers::tracker {
namespace {

constexpr std::uint8_t kNone = 0;
constexpr std::uint8_t kBright = 1;
constexpr std::uint8_t kDark = 2;
// The full-resolution walk from the scanned extreme toward the tip.
constexpr int kMaxTipWalk = 400;
constexpr int kTipWalkHalfWidth = 3;

// Distance from (x, y) to the nearest border of the image.
double border_distance(const ImageView& img, double x, double y) {
  return std::min(std::min(x, img.width - 1.0 - x), std::min(y, img.height - 1.0 - y));
}

// Unit vector pointing away from the border the tweezers enter from (kAuto: none).
void away_from(Side side, double& x, double& y) {
  switch (side) {
    case Side::kAuto:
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

// Whether no sample of the row g[0..gw) is of a class that is on: darker than lo
// (dark_bit set) or brighter than hi (bright_bit set). Branch-free, so it vectorises.
inline bool row_is_background(const std::uint8_t* g, int gw, std::uint8_t lo, std::uint8_t hi,
                              std::uint8_t dark_bit, std::uint8_t bright_bit) noexcept {
  std::uint8_t row_min = 255, row_max = 0;
  for (int gx = 0; gx < gw; ++gx) {
    row_min = std::min(row_min, g[gx]);
    row_max = std::max(row_max, g[gx]);
  }
  return (dark_bit == kNone || row_min > lo) && (bright_bit == kNone || row_max < hi);
}

// The class bits of every sample of the row into cls (branch-free, so it vectorises).
inline void classify_row(const std::uint8_t* g, int gw, std::uint8_t lo, std::uint8_t hi,
                         std::uint8_t dark_bit, std::uint8_t bright_bit,
                         std::uint8_t* cls) noexcept {
  for (int gx = 0; gx < gw; ++gx) {
    const std::uint8_t v = g[gx];
    cls[gx] = static_cast<std::uint8_t>((v >= hi ? bright_bit : 0) | (v <= lo ? dark_bit : 0));
  }
}

// The centroid (mx, my) and the unit principal axis (ax, ay) of a blob's second moments
// (Moments: the acquirer's Blob, with its sample count n and sums sx, sy, sxx, sxy, syy).
template <class Moments>
void principal_axis(const Moments& b, double& mx, double& my, double& ax, double& ay) noexcept {
  mx = b.sx / b.n;
  my = b.sy / b.n;
  const double cxx = b.sxx / b.n - mx * mx;
  const double cxy = b.sxy / b.n - mx * my;
  const double cyy = b.syy / b.n - my * my;
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  ax = std::cos(angle);
  ay = std::sin(angle);
}

// From (px, py), steps of one pixel along the unit axis (ax, ay) while the image stays
// darker than dark_thr within kTipWalkHalfWidth of the line (three misses end it); tip_x,
// tip_y become the last dark step, or stay as they are when there is none.
void walk_to_tip(const ImageView& img, double dark_thr, double ax, double ay, double px, double py,
                 double& tip_x, double& tip_y) noexcept {
  const double nx = -ay, ny = ax;
  double last_x = tip_x, last_y = tip_y;
  for (int step = 0, misses = 0; step < kMaxTipWalk && misses < 3; ++step) {
    px += ax;
    py += ay;
    bool dark = false;
    for (int off = -kTipWalkHalfWidth; off <= kTipWalkHalfWidth && !dark; ++off) {
      const int x = round_to_int(px + nx * off);
      const int y = round_to_int(py + ny * off);
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      dark = img.at(x, y) < dark_thr;
    }
    if (dark) {
      misses = 0;
      last_x = px;
      last_y = py;
    } else {
      ++misses;
    }
  }
  tip_x = last_x;
  tip_y = last_y;
}

}  // namespace

Acquirer::Acquirer(const AcquisitionConfig& acq, const TargetConfig& target, const TipConfig& tip,
                   int max_width, int max_height)
    : acq_(acq), target_(target), tip_(tip) {
  const int s = acq_.subsample;
  grid_w_ = (max_width - 1) / s + 1;
  grid_h_ = (max_height - 1) / s + 1;
  const auto cells = static_cast<std::size_t>(grid_w_) * static_cast<std::size_t>(grid_h_);
  // A run needs at least one sample and a gap before the next of its class: half the
  // cells, plus one per row.
  const std::size_t max_runs = cells / 2 + static_cast<std::size_t>(grid_h_) + 1;
  runs_.resize(max_runs);
  parent_.assign(max_runs, -1);
  blobs_.resize(kMaxBlobs);
  grid_.assign(cells, 0);
  classes_.assign((static_cast<std::size_t>(grid_w_) + 7) / 8 * 8, kNone);
  histogram_.assign(kHistogramSize, 0);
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

int Acquirer::label_runs(int gw, int gh, double bright_thr, double dark_thr,
                         AcquisitionResult& out) noexcept {
  // Integer thresholds for the integer samples: v > bright_thr <=> v >= floor(bright_thr) + 1,
  // v < dark_thr <=> v <= ceil(dark_thr) - 1; a class whose threshold is out of 0..255
  // matches nothing.
  const int bright_min = static_cast<int>(std::floor(bright_thr)) + 1;
  const int dark_max = static_cast<int>(std::ceil(dark_thr)) - 1;
  const auto hi = static_cast<std::uint8_t>(std::clamp(bright_min, 0, 255));
  const auto lo = static_cast<std::uint8_t>(std::clamp(dark_max, 0, 255));
  const std::uint8_t bright_bit = bright_min <= 255 ? kBright : kNone;
  const std::uint8_t dark_bit = dark_max >= 0 ? kDark : kNone;
  std::uint8_t* cls = classes_.data();
  std::fill(cls + gw, cls + classes_.size(), kNone);
  const int max_runs = static_cast<int>(runs_.size());
  int runs = 0;
  int prev_begin = 0, prev_end = 0;
  for (int gy = 0; gy < gh; ++gy) {
    const std::uint8_t* g = grid_.data() + static_cast<std::ptrdiff_t>(gy) * gw;
    const int row_begin = runs;
    // Most rows are all background: their range of levels says so without classifying
    // each sample.
    if (row_is_background(g, gw, lo, hi, dark_bit, bright_bit)) {
      prev_begin = prev_end = runs;
      continue;
    }
    classify_row(g, gw, lo, hi, dark_bit, bright_bit, cls);
    std::uint8_t open = kNone;
    for (int gx = 0; gx < gw;) {
      // Eight background samples at a time.
      if ((gx & 7) == 0) {
        std::uint64_t word = 0;
        std::memcpy(&word, cls + gx, sizeof word);
        if (word == 0) {
          open = kNone;
          gx += 8;
          continue;
        }
      }
      const std::uint8_t c = cls[gx];
      const double v = g[gx];
      if (c != open) {
        open = c;
        if (c != kNone) {
          if (runs >= max_runs) {
            out.overflow = true;
            return runs;
          }
          Run& r = runs_[static_cast<std::size_t>(runs)];
          r.y = gy;
          r.x0 = r.x1 = gx;
          r.cls = c;
          r.sgrey = v;
          parent_[static_cast<std::size_t>(runs)] = -1;
          ++runs;
        }
      } else if (c != kNone) {
        Run& r = runs_[static_cast<std::size_t>(runs - 1)];
        r.x1 = gx;
        r.sgrey += v;
      }
      ++gx;
    }
    // Join each run to the same-class runs of the row above that it touches (4-connected);
    // both lists are sorted by x, so one merge pass does it.
    int j = prev_begin;
    for (int i = row_begin; i < runs; ++i) {
      const Run& r = runs_[static_cast<std::size_t>(i)];
      while (j < prev_end && runs_[static_cast<std::size_t>(j)].x1 < r.x0) ++j;
      for (int k = j; k < prev_end && runs_[static_cast<std::size_t>(k)].x0 <= r.x1; ++k) {
        if (runs_[static_cast<std::size_t>(k)].cls == r.cls) unite(i, k);
      }
    }
    prev_begin = row_begin;
    prev_end = runs;
  }
  return runs;
}

void Acquirer::run(const ImageView& img, AcquisitionResult& out) noexcept {
  out = AcquisitionResult{};
  const int s = acq_.subsample;
  const int gw = (img.width - 1) / s + 1;
  const int gh = (img.height - 1) / s + 1;
  if (img.data == nullptr || img.width < 2 || img.height < 2 || gw > grid_w_ || gh > grid_h_)
    return;
  gather_scan_grid(img, s, gw, gh, grid_.data());
  const double bg = scan_background(grid_.data(), gw, gh, histogram_.data());
  out.background = bg;
  const int runs = label_runs(gw, gh, bg + acq_.bright_delta, bg - acq_.dark_delta, out);

  // Number the roots and accumulate each blob's moments from its runs in closed form.
  int blobs = 0;
  for (int i = 0; i < runs; ++i) {
    const Run& run = runs_[static_cast<std::size_t>(i)];
    const int root = find(i);
    int id = parent_[static_cast<std::size_t>(root)];
    if (id == -1) {
      if (static_cast<std::size_t>(blobs) >= kMaxBlobs) {
        out.overflow = true;
        continue;
      }
      id = -(blobs + 2);
      parent_[static_cast<std::size_t>(root)] = id;
      Blob& b = blobs_[static_cast<std::size_t>(blobs)];
      b = Blob{};
      b.cls = run.cls;
      b.root = root;
      b.min_x = run.x0;
      b.max_x = run.x1;
      b.min_y = b.max_y = run.y;
      ++blobs;
    }
    Blob& b = blobs_[static_cast<std::size_t>(-id - 2)];
    const double len = run.x1 - run.x0 + 1;
    const double a = run.x0, e = run.x1;
    // Sums over gx = x0..x1 of gx and gx^2, scaled to pixels.
    const double sum_x = s * len * (a + e) / 2.0;
    const double sum_xx = s * s * (e * (e + 1) * (2 * e + 1) - (a - 1) * a * (2 * a - 1)) / 6.0;
    const double y = run.y * s;
    b.n += static_cast<int>(len);
    b.sx += sum_x;
    b.sy += y * len;
    b.sxx += sum_xx;
    b.sxy += y * sum_x;
    b.syy += y * y * len;
    b.sgrey += run.sgrey;
    b.min_x = std::min(b.min_x, run.x0);
    b.max_x = std::max(b.max_x, run.x1);
    b.min_y = std::min(b.min_y, run.y);
    b.max_y = std::max(b.max_y, run.y);
  }
  pick_target(blobs, out);
  pick_tweezers(img, runs, blobs, out);
}

void Acquirer::pick_target(int blobs, AcquisitionResult& out) const noexcept {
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

void Acquirer::pick_tweezers(const ImageView& img, int runs, int blobs,
                             AcquisitionResult& out) noexcept {
  int best = -1;
  for (int k = 0; k < blobs; ++k) {
    const Blob& b = blobs_[static_cast<std::size_t>(k)];
    if (b.cls != kDark || b.n < acq_.min_tip_samples) continue;
    if (best < 0 || b.n > blobs_[static_cast<std::size_t>(best)].n) best = k;
  }
  if (best < 0) return;
  const Blob& b = blobs_[static_cast<std::size_t>(best)];
  double mx = 0, my = 0, ax = 0, ay = 0;
  principal_axis(b, mx, my, ax, ay);
  // The member samples farthest along the axis either way are ends of the blob's runs.
  const int s = acq_.subsample;
  const int root_id = -(best + 2);
  double hi = -1e300, lo = 1e300;
  double hi_x = 0, hi_y = 0, lo_x = 0, lo_y = 0;
  for (int i = 0; i < runs; ++i) {
    if (parent_[static_cast<std::size_t>(find(i))] != root_id) continue;
    const Run& r = runs_[static_cast<std::size_t>(i)];
    for (const int gx : {r.x0, r.x1}) {
      const double proj = (gx * s - mx) * ax + (r.y * s - my) * ay;
      if (proj > hi) {
        hi = proj;
        hi_x = gx * s;
        hi_y = r.y * s;
      }
      if (proj < lo) {
        lo = proj;
        lo_x = gx * s;
        lo_y = r.y * s;
      }
    }
  }
  bool flip = false;
  if (tip_.from == Side::kAuto) {
    // The tweezers come in from outside the view: their base is the end that touches a
    // border. When both or neither do, it is the wider end (more samples near it).
    const double touch = 1.5 * s;
    const bool hi_touches = border_distance(img, hi_x, hi_y) < touch;
    const bool lo_touches = border_distance(img, lo_x, lo_y) < touch;
    if (hi_touches != lo_touches) {
      flip = hi_touches;
    } else {
      const double reach = 4.0 * s;
      int near_hi = 0, near_lo = 0;
      for (int i = 0; i < runs; ++i) {
        if (parent_[static_cast<std::size_t>(find(i))] != root_id) continue;
        const Run& r = runs_[static_cast<std::size_t>(i)];
        for (int gx = r.x0; gx <= r.x1; ++gx) {
          const double proj = (gx * s - mx) * ax + (r.y * s - my) * ay;
          near_hi += proj > hi - reach ? 1 : 0;
          near_lo += proj < lo + reach ? 1 : 0;
        }
      }
      flip = near_hi > near_lo;
    }
  } else {
    double wx = 0;
    double wy = 0;
    away_from(tip_.from, wx, wy);
    flip = ax * wx + ay * wy < 0.0;
  }
  if (flip) {
    ax = -ax;
    ay = -ay;
  }
  const double best_proj = flip ? -lo : hi;
  out.tweezers.tip_x = flip ? lo_x : hi_x;
  out.tweezers.tip_y = flip ? lo_y : hi_y;
  // A tapered tip narrower than the scan step slips between the scanned pixels, so the
  // scan's extreme can lie far behind the real tip: follow the axis at full resolution
  // while the silhouette stays dark across a few pixels of the midline.
  const double dark_thr = out.background - acq_.dark_delta;
  // Start on the axis line through the centroid, level with the scanned extreme.
  walk_to_tip(img, dark_thr, ax, ay, mx + ax * best_proj, my + ay * best_proj, out.tweezers.tip_x,
              out.tweezers.tip_y);
  out.tweezers.found = true;
  out.tweezers.axis_x = ax;
  out.tweezers.axis_y = ay;
  out.tweezers.level = b.sgrey / b.n;
}

}  // namespace tweezers::tracker
