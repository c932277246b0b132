#include "tests/tracker/independent_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace tweezers::tracker::testing {
namespace {

constexpr int kSuper = 8;  // supersamples per pixel side near edges

// The bounds of what the objects cover over an exposure [px] (empty: x1 < x0).
struct Box {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;

  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  void add_disc(double u, double v, double r) {
    x0 = std::min(x0, u - r);
    x1 = std::max(x1, u + r);
    y0 = std::min(y0, v - r);
    y1 = std::max(y1, v + r);
  }
};
constexpr std::size_t kNoiseTable = 1 << 16;

struct Speck {
  double u, v, sigma, amplitude;
};

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

void blur_region(std::vector<float>& buf, int width, int height, int x0, int y0, int x1, int y1,
                 double sigma) {
  if (!(sigma > 0.0)) return;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    k[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += k[static_cast<std::size_t>(i + radius)];
  }
  for (auto& w : k) w /= sum;
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<float> tmp(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  auto at = [&](int x, int y) {
    x = std::clamp(x, 0, width - 1);
    y = std::clamp(y, 0, height - 1);
    return static_cast<double>(buf[static_cast<std::size_t>(y) * width + x]);
  };
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      double s = 0;
      for (int i = -radius; i <= radius; ++i)
        s += k[static_cast<std::size_t>(i + radius)] * at(x + i, y);
      tmp[static_cast<std::size_t>(y - y0) * w + (x - x0)] = static_cast<float>(s);
    }
  }
  // The columns read the horizontally blurred rows inside the region, and the untouched
  // buffer beyond it (a linear gradient there, which a symmetric blur leaves alone).
  std::vector<float> out(tmp.size());
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      double s = 0;
      for (int i = -radius; i <= radius; ++i) {
        const int yy = y + i;
        const double v =
            (yy >= y0 && yy <= y1)
                ? static_cast<double>(tmp[static_cast<std::size_t>(yy - y0) * w + (x - x0)])
                : at(x, yy);
        s += k[static_cast<std::size_t>(i + radius)] * v;
      }
      out[static_cast<std::size_t>(y - y0) * w + (x - x0)] = static_cast<float>(s);
    }
  }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      buf[static_cast<std::size_t>(y) * width + x] =
          out[static_cast<std::size_t>(y - y0) * w + (x - x0)];
}

}  // namespace

IndependentSequence::IndependentSequence(const SequenceConfig& config) : c_(config) {
  axis(ax_, ay_);
  const double h = c_.taper_half_angle_deg * std::numbers::pi / 180.0;
  cos_h_ = std::cos(h);
  sin_h_ = std::sin(h);
  const double ln =
      std::sqrt(c_.light_x * c_.light_x + c_.light_y * c_.light_y + c_.light_z * c_.light_z);
  light_ = {c_.light_x / ln, c_.light_y / ln, c_.light_z / ln};
  // Blinn's half vector between the light and the camera (0, 0, 1).
  half_ = {light_[0], light_[1], light_[2] + 1.0};
  const double hn = std::sqrt(half_[0] * half_[0] + half_[1] * half_[1] + half_[2] * half_[2]);
  for (auto& v : half_) v /= hn;
  std::mt19937_64 rng(mix(c_.seed ^ 0x5EEDULL));
  std::normal_distribution<float> n(0.0F, 1.0F);
  noise_.resize(kNoiseTable);
  for (auto& v : noise_) v = n(rng);
}

void IndependentSequence::axis(double& ax, double& ay) const {
  const double a = c_.angle_deg * std::numbers::pi / 180.0;
  ax = c_.from_right ? -std::cos(a) : std::cos(a);
  ay = std::sin(a);
}

PointTruth IndependentSequence::target_at(double t) const {
  return {c_.path.u(t), c_.path.v(t), c_.path.vel_u(t) / c_.period_s,
          c_.path.vel_v(t) / c_.period_s};
}

PointTruth IndependentSequence::tip_at(double t) const {
  double ax = 0, ay = 0;
  axis(ax, ay);
  const double wu = 2.0 * std::numbers::pi / c_.wobble_period_u;
  const double wv = 2.0 * std::numbers::pi / c_.wobble_period_v;
  const double back = c_.radius + c_.gap_px;
  PointTruth p = target_at(t);
  p.u += -ax * back + c_.wobble_px * std::sin(wu * t);
  p.v += -ay * back + c_.wobble_px * std::sin(wv * t + 1.0);
  p.du += c_.wobble_px * wu * std::cos(wu * t) / c_.period_s;
  p.dv += c_.wobble_px * wv * std::cos(wv * t + 1.0) / c_.period_s;
  return p;
}

// The level at (x, y) with the sphere centred at (cu, cv) and the apex at (tu, tv);
// covered: some object is there.
double IndependentSequence::shade_point(double x, double y, double cu, double cv, double tu,
                                        double tv, double base, bool& covered) const {
  covered = false;
  double value = base;
  if (c_.disc) {
    const double dx = (x - cu) / c_.radius, dy = (y - cv) / c_.radius;
    const double rr = dx * dx + dy * dy;
    if (rr <= 1.0) {
      const double nz = std::sqrt(1.0 - rr);
      const double diffuse = std::max(0.0, dx * light_[0] + dy * light_[1] + nz * light_[2]);
      const double spec =
          std::pow(std::max(0.0, dx * half_[0] + dy * half_[1] + nz * half_[2]), c_.shininess);
      value = c_.ambient + c_.diffuse * diffuse + c_.specular * spec;
      covered = true;
    }
  }
  if (c_.tweezers) {
    const double s = (x - tu) * ax_ + (y - tv) * ay_;
    const double w = std::abs(-(x - tu) * ay_ + (y - tv) * ax_);
    if (w * cos_h_ + s * sin_h_ <= 0.0 && w <= c_.shaft_half_width) {
      const double f = w / c_.shaft_half_width;
      value = c_.grey + 8.0 * f * f;
      covered = true;
    }
  }
  return value;
}

double IndependentSequence::supersample(double x, double y, double cu, double cv, double tu,
                                        double tv, double base) const {
  bool covered = false;
  double sum = 0;
  for (int sy = 0; sy < kSuper; ++sy) {
    for (int sx = 0; sx < kSuper; ++sx) {
      const double px = x - 0.5 + (sx + 0.5) / kSuper;
      const double py = y - 0.5 + (sy + 0.5) / kSuper;
      sum += shade_point(px, py, cu, cv, tu, tv, base, covered);
    }
  }
  return sum;
}

void IndependentSequence::draw_objects(double t0, double t1, std::vector<float>& buf, int& x0,
                                       int& y0, int& x1, int& y1) const {
  const int W = c_.width, H = c_.height;
  // Time samples across the exposure: enough that each moves the scene < 0.2 px.
  const PointTruth a = tip_at(t0), b = tip_at(t1), ta = target_at(t0), tb = target_at(t1);
  const double travel =
      std::max(std::hypot(b.u - a.u, b.v - a.v), std::hypot(tb.u - ta.u, tb.v - ta.v));
  const int samples = std::clamp(static_cast<int>(std::ceil(travel / 0.2)) + 1, 1, 48);
  std::vector<double> cu(samples), cv(samples), tu(samples), tv(samples);
  Box box;
  double ax = 0, ay = 0;
  axis(ax, ay);
  for (int i = 0; i < samples; ++i) {
    const double t = samples == 1 ? t0 : t0 + (i + 0.5) / samples * (t1 - t0);
    const PointTruth d = target_at(t), p = tip_at(t);
    cu[i] = d.u;
    cv[i] = d.v;
    tu[i] = p.u;
    tv[i] = p.v;
    if (c_.disc) box.add_disc(d.u, d.v, c_.radius);
    if (c_.tweezers) {
      // The wedge from its apex back to well past the frame's border.
      const double far = 4000.0, nx = -ay, ny = ax, hw = c_.shaft_half_width;
      for (const double sx : {0.0, far}) {
        for (const double sw : {-hw, hw}) {
          box.add(p.u - ax * sx + nx * sw, p.v - ay * sx + ny * sw);
        }
      }
    }
  }
  const int margin = 3 + static_cast<int>(std::ceil(3.0 * c_.optics_sigma));
  x0 = std::clamp(static_cast<int>(std::floor(box.x0)) - margin, 0, W - 1);
  y0 = std::clamp(static_cast<int>(std::floor(box.y0)) - margin, 0, H - 1);
  x1 = std::clamp(static_cast<int>(std::ceil(box.x1)) + margin, 0, W - 1);
  y1 = std::clamp(static_cast<int>(std::ceil(box.y1)) + margin, 0, H - 1);
  if (box.x1 < box.x0) {
    x1 = x0 - 1;
    return;
  }
  const double tip_travel = std::hypot(b.u - a.u, b.v - a.v) + 2.0;
  const double disc_travel = std::hypot(tb.u - ta.u, tb.v - ta.v) + 2.0;
  auto wedge_distance = [&](double x, double y, double px, double py) {
    const double s = (x - px) * ax + (y - py) * ay;
    const double w = std::abs(-(x - px) * ay + (y - py) * ax);
    return std::max(w * cos_h_ + s * sin_h_, w - c_.shaft_half_width);
  };
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      // Pixels that no object reaches during the exposure keep the background.
      const bool near_disc = c_.disc && std::hypot(x - cu[0], y - cv[0]) < c_.radius + disc_travel;
      const double d0 = c_.tweezers ? wedge_distance(x, y, tu[0], tv[0]) : 1e9;
      if (!near_disc && d0 > tip_travel) continue;
      // Deep inside the wedge over the whole exposure (and away from the disc): its level.
      const std::size_t idx = static_cast<std::size_t>(y) * W + x;
      const double base = static_cast<double>(buf[idx]);
      if (!near_disc && d0 < -tip_travel) {
        bool covered = false;
        buf[idx] = static_cast<float>(shade_point(x, y, cu[0], cv[0], tu[0], tv[0], base, covered));
        continue;
      }
      double acc = 0;
      for (int i = 0; i < samples; ++i) {
        // Near an edge (or on the sphere's limb, whose shading changes fast) the pixel is
        // the mean of kSuper^2 point samples; elsewhere its centre.
        bool edge = false;
        if (c_.disc) {
          const double r = std::hypot(x - cu[i], y - cv[i]);
          edge = std::abs(r - c_.radius) < 1.5;
        }
        if (c_.tweezers && !edge) edge = std::abs(wedge_distance(x, y, tu[i], tv[i])) < 0.75;
        bool covered = false;
        if (!edge) {
          acc += shade_point(x, y, cu[i], cv[i], tu[i], tv[i], base, covered);
          continue;
        }
        acc += supersample(x, y, cu[i], cv[i], tu[i], tv[i], base) / (kSuper * kSuper);
      }
      buf[idx] = static_cast<float>(acc / samples);
    }
  }
}

IndependentFrame IndependentSequence::frame(int k) const {
  const int W = c_.width, H = c_.height;
  IndependentFrame f;
  f.width = W;
  f.height = H;
  f.stamp_ns = static_cast<std::uint64_t>(std::llround((k + 1.0) * c_.period_s * 1e9));
  f.exposure_us = static_cast<std::uint32_t>(std::lround(c_.exposure_s * 1e6));
  const double t0 = k;
  const double t1 = k + c_.exposure_s / c_.period_s;
  const double tm = 0.5 * (t0 + t1);
  f.target_start = target_at(t0);
  f.target_mid = target_at(tm);
  f.tip_start = tip_at(t0);
  f.tip_mid = tip_at(tm);
  axis(f.axis_u, f.axis_v);

  std::vector<float> buf(static_cast<std::size_t>(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      buf[static_cast<std::size_t>(y) * W + x] = static_cast<float>(
          c_.background + c_.gradient_u * (x - 0.5 * W) + c_.gradient_v * (y - 0.5 * H));
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  draw_objects(t0, t1, buf, x0, y0, x1, y1);
  if (x1 >= x0) blur_region(buf, W, H, x0, y0, x1, y1, c_.optics_sigma);

  // Dust: the same few specks in every frame of the sequence.
  std::mt19937_64 rng(mix(c_.seed * 31 + 7));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int i = 0; i < c_.specks; ++i) {
    const Speck s{20 + u01(rng) * (W - 40), 20 + u01(rng) * (H - 40), 0.5 + 0.4 * u01(rng),
                  60 + 60 * u01(rng)};
    const int r = 3;
    for (int y = static_cast<int>(s.v) - r; y <= static_cast<int>(s.v) + r; ++y)
      for (int x = static_cast<int>(s.u) - r; x <= static_cast<int>(s.u) + r; ++x) {
        const double d2 = (x - s.u) * (x - s.u) + (y - s.v) * (y - s.v);
        buf[static_cast<std::size_t>(y) * W + x] +=
            static_cast<float>(s.amplitude * std::exp(-0.5 * d2 / (s.sigma * s.sigma)));
      }
  }

  f.pixels.resize(buf.size());
  std::uint64_t state = mix(c_.seed * 1000003ULL + static_cast<std::uint64_t>(k)) | 1U;
  for (std::size_t i = 0; i < buf.size(); ++i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    const double v = static_cast<double>(buf[i]) +
                     c_.noise_sigma * static_cast<double>(noise_[state & (kNoiseTable - 1)]);
    f.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  }
  return f;
}

}  // namespace tweezers::tracker::testing
