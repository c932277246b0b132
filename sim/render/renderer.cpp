#include "sim/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace tweezers::sim_render {
namespace {

// Half the diagonal of a unit pixel: farther than this from an edge, a pixel is fully in
// or fully out of a disc.
constexpr double kHalfDiagonal = 0.70710678118654752 + 1e-9;

// Pixel columns whose squares can meet the extent [x_min, x_max] (pixel i spans
// [i - 0.5, i + 0.5]), clipped to [lo, hi).
void columns(double x_min, double x_max, int lo, int hi, int& first, int& end) {
  const double a = std::floor(x_min + 0.5);
  const double b = std::floor(x_max + 0.5) + 1.0;
  first = static_cast<int>(std::clamp(a, static_cast<double>(lo), static_cast<double>(hi)));
  end = static_cast<int>(std::clamp(b, static_cast<double>(lo), static_cast<double>(hi)));
}

}  // namespace

Renderer::Renderer(const SensorConfig& sensor)
    : sensor_(sensor),
      noise_((check_sensor(sensor).empty() ? sensor.noise_sigma : 0.0), sensor.noise_seed,
             kMaxWidth),
      base_(kMaxWidth),
      disc_sum_(kMaxWidth),
      cover_sum_(kMaxWidth) {
  if (const std::string e = check_sensor(sensor); !e.empty()) throw RenderError(e);
  noise_.fill_flat(sensor.background_grey, background_row_);
  noise_.fill_flat(sensor.table_grey, table_row_);
}

void Renderer::set_noise_sigma(double sigma) {
  SensorConfig next = sensor_;
  next.noise_sigma = sigma;
  if (const std::string e = check_sensor(next); !e.empty()) throw RenderError(e);
  sensor_ = next;
  noise_.set_sigma(sigma);
  noise_.fill_flat(sensor_.background_grey, background_row_);
  noise_.fill_flat(sensor_.table_grey, table_row_);
}

Renderer::Span Renderer::disc_span(int k, int y) const noexcept {
  const DiscSample& c = disc_[static_cast<std::size_t>(k)];
  const double y0 = y - 0.5;
  const double y1 = y + 0.5;
  const double dy = c.v < y0 ? y0 - c.v : (c.v > y1 ? c.v - y1 : 0.0);
  if (dy >= disc_radius_) return {};
  const double h = std::sqrt(disc_radius_ * disc_radius_ - dy * dy);
  Span s;
  columns(c.u - h, c.u + h, roi_lo_, roi_hi_, s.lo, s.hi);
  return s;
}

Renderer::Span Renderer::tweezers_span(int k, int y) noexcept {
  const auto i = static_cast<std::size_t>(k);
  tweezers_edge_count_[i] = 0;
  if (y + 0.5 < tweezers_top_[i] || y - 0.5 > tweezers_bottom_[i]) return {};
  double x_min = 0.0;
  double x_max = 0.0;
  tweezers_edge_count_[i] =
      polygon_band(tweezers_[i], y - 0.5, y + 0.5, tweezers_edges_[i], x_min, x_max);
  if (tweezers_edge_count_[i] == 0) return {};
  Span s;
  columns(x_min, x_max, roi_lo_, roi_hi_, s.lo, s.hi);
  return s;
}

void Renderer::shade_disc(int k, int y, Span span) noexcept {
  const DiscSample& c = disc_[static_cast<std::size_t>(k)];
  const double r = disc_radius_;
  const double inv_r = 1.0 / r;
  const double outer2 = (r + kHalfDiagonal) * (r + kHalfDiagonal);
  const double inner = r - kHalfDiagonal;
  const double inner2 = inner > 0.0 ? inner * inner : -1.0;
  const double dy = y - c.v;
  const double shadow = shadow_grey_;
  const double gain = lit_grey_ - shadow_grey_;
  const DiscRow row = make_disc_row(r, dy - 0.5, dy + 0.5);
  // Area left of the boundary between columns x and x + 1, kept for the next pixel: rim
  // pixels come in runs, so each boundary's arcsines are evaluated once.
  int known_boundary = span.lo - 2;
  double known_area = 0.0;
  const auto area_left_of_boundary = [&](int boundary) {
    if (boundary == known_boundary) return known_area;
    return disc_row_area_left_of(row, boundary + 0.5 - c.u);
  };
  // Pixels wholly inside need only the shading: a branch-free float loop the compiler
  // vectorises. The rim runs either side take the exact-area path below.
  int inside_lo = span.hi;
  int inside_hi = span.hi;
  if (inner2 > dy * dy) {
    const double w = std::sqrt(inner2 - dy * dy);
    const auto lo_d = static_cast<double>(span.lo);
    const auto hi_d = static_cast<double>(span.hi);
    inside_lo = static_cast<int>(std::clamp(std::ceil(c.u - w), lo_d, hi_d));
    inside_hi = static_cast<int>(std::clamp(std::floor(c.u + w) + 1.0, lo_d, hi_d));
    inside_hi = std::max(inside_hi, inside_lo);
  }
  {
    float* __restrict sum = disc_sum_.data();
    const float* __restrict base = base_.data();
    const auto cu = static_cast<float>(c.u);
    const auto inv_r2 = static_cast<float>(inv_r * inv_r);
    const auto dy2 = static_cast<float>(dy * dy * inv_r * inv_r);
    const auto lx = static_cast<float>(light_[0] * inv_r);
    const auto ly = static_cast<float>(dy * light_[1] * inv_r);
    const auto lz = static_cast<float>(light_[2]);
    const auto shadow_f = static_cast<float>(shadow);
    const auto gain_f = static_cast<float>(gain);
    for (int x = inside_lo; x < inside_hi; ++x) {
      const float dx = static_cast<float>(x) - cu;
      const float nz = std::sqrt(std::max(0.0f, 1.0f - dx * dx * inv_r2 - dy2));
      const float cosine = dx * lx + ly + nz * lz;
      const auto i = static_cast<std::size_t>(x);
      sum[i] += shadow_f + gain_f * std::max(0.0f, cosine) - base[i];
    }
  }
  for (int x = span.lo; x < span.hi; ++x) {
    if (x == inside_lo) x = inside_hi;
    if (x >= span.hi) break;
    const double dx = x - c.u;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= outer2) continue;
    double coverage = 1.0;
    if (d2 > inner2) {
      const double left = area_left_of_boundary(x - 1);
      known_area = area_left_of_boundary(x);
      known_boundary = x;
      coverage = known_area - left;
    }
    if (coverage <= 0.0) continue;
    // Shade with the normal under the pixel centre (on the limb for rim pixels whose
    // centre lies outside).
    const double rho2 = d2 * inv_r * inv_r;
    double cosine = 0.0;
    if (rho2 < 1.0) {
      cosine = (dx * light_[0] + dy * light_[1]) * inv_r + std::sqrt(1.0 - rho2) * light_[2];
    } else {
      cosine = (dx * light_[0] + dy * light_[1]) / std::sqrt(d2);
    }
    const double grey = shadow + gain * std::max(0.0, cosine);
    const auto i = static_cast<std::size_t>(x);
    disc_sum_[i] += static_cast<float>(coverage * (grey - static_cast<double>(base_[i])));
  }
}

void Renderer::shade_tweezers(int k, int y, Span span) noexcept {
  const ConvexPolygon& poly = tweezers_[static_cast<std::size_t>(k)];
  const int* edges = tweezers_edges_[static_cast<std::size_t>(k)];
  const int edge_count = tweezers_edge_count_[static_cast<std::size_t>(k)];
  // Columns whose whole pixel is inside every edge's half-plane need no coverage test.
  double inner_lo = -std::numeric_limits<double>::infinity();
  double inner_hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < edge_count; ++i) {
    const auto& e = poly.edge[static_cast<std::size_t>(edges[i])];
    const double rhs = e.c - e.footprint - e.ny * y;  // need nx * x <= rhs
    if (std::abs(e.nx) < 1e-12) {
      if (rhs < 0.0) inner_lo = std::numeric_limits<double>::infinity();  // none inside
    } else if (e.nx > 0.0) {
      inner_hi = std::min(inner_hi, rhs * e.inv_nx);
    } else {
      inner_lo = std::max(inner_lo, rhs * e.inv_nx);
    }
  }
  int full_lo = span.hi;
  int full_hi = span.hi;
  if (inner_lo <= inner_hi) {
    full_lo = static_cast<int>(std::clamp(std::ceil(inner_lo), static_cast<double>(span.lo),
                                          static_cast<double>(span.hi)));
    full_hi = static_cast<int>(std::clamp(std::floor(inner_hi) + 1.0, static_cast<double>(full_lo),
                                          static_cast<double>(span.hi)));
  }
  const auto edge_pixels = [&](int lo, int hi) {
    if (lo >= hi) return;
    // Edges that hold the whole run inside their half-plane cannot change its coverage
    // (s is linear in x, so both ends tell); usually one edge is left, and its exact
    // fraction is all a pixel needs.
    int active[ConvexPolygon::kMaxVertices];
    int n = 0;
    for (int i = 0; i < edge_count; ++i) {
      const auto& e = poly.edge[static_cast<std::size_t>(edges[i])];
      const double s_lo = e.nx * lo + e.ny * y - e.c;
      const double s_hi = e.nx * (hi - 1) + e.ny * y - e.c;
      if (std::max(s_lo, s_hi) > -e.footprint) active[n++] = edges[i];
    }
    if (n == 1) {
      const Edge& e = poly.edge[static_cast<std::size_t>(active[0])];
      for (int x = lo; x < hi; ++x) {
        cover_sum_[static_cast<std::size_t>(x)] += static_cast<float>(edge_fraction(e, x, y));
      }
      return;
    }
    for (int x = lo; x < hi; ++x) {
      cover_sum_[static_cast<std::size_t>(x)] +=
          static_cast<float>(polygon_pixel_coverage(poly, active, n, x, y));
    }
  };
  edge_pixels(span.lo, full_lo);
  for (int x = full_lo; x < full_hi; ++x) cover_sum_[static_cast<std::size_t>(x)] += 1.0f;
  edge_pixels(full_hi, span.hi);
}

Renderer::Span Renderer::row_spans(const Scene& sc, int y) noexcept {
  Span dirty{roi_hi_, roi_lo_};
  const auto add = [&dirty](Span s) {
    if (s.lo < s.hi) {
      dirty.lo = std::min(dirty.lo, s.lo);
      dirty.hi = std::max(dirty.hi, s.hi);
    }
  };
  // Most rows meet neither primitive at any sample: one test each instead of a span
  // search per sample.
  const bool disc_row = sc.disc.enabled && y + 0.5 > disc_top_ && y - 0.5 < disc_bottom_;
  const bool tweezers_row =
      sc.tweezers.enabled && y + 0.5 >= tweezers_top_all_ && y - 0.5 <= tweezers_bottom_all_;
  for (int k = 0; k < disc_samples_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    disc_spans_[i] = disc_row ? disc_span(k, y) : Span{};
    add(disc_spans_[i]);
  }
  for (int k = 0; k < tweezers_samples_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    tweezers_spans_[i] = tweezers_row ? tweezers_span(k, y) : Span{};
    add(tweezers_spans_[i]);
  }
  // The table edge: s = nx * u + (ny * y - c) is the signed distance from the edge (> 0
  // above it, on the background); pixels with |s| < footprint are partly table.
  const ConvexPolygon::Edge& te = table_edge_;
  const double row_term = te.ny * y - te.c;
  if (sc.table.enabled) {
    if (std::abs(te.nx) < 1e-12) {
      if (std::abs(row_term) < te.footprint) add({roi_lo_, roi_hi_});
    } else {
      const double a = (-te.footprint - row_term) / te.nx;
      const double b = (te.footprint - row_term) / te.nx;
      Span s;
      columns(std::min(a, b), std::max(a, b), roi_lo_, roi_hi_, s.lo, s.hi);
      add(s);
    }
  }
  return dirty;
}

void Renderer::render_row(const Scene& sc, int y, std::uint8_t* out_row) {
  const std::uint32_t offset = NoiseTable::row_offset(sc.frame_seed, y);
  const Span dirty = row_spans(sc, y);
  const ConvexPolygon::Edge& te = table_edge_;
  const double row_term = te.ny * y - te.c;
  const auto flat_row = [&](int x) -> const std::uint8_t* {
    const bool on_table = sc.table.enabled && te.nx * x + row_term < 0.0;
    return (on_table ? table_row_ : background_row_).data() + offset;
  };
  std::uint8_t* out = out_row - roi_lo_;  // indexed by sensor column
  if (dirty.lo >= dirty.hi) {
    std::memcpy(out + roi_lo_, flat_row(roi_lo_) + roi_lo_,
                static_cast<std::size_t>(roi_hi_ - roi_lo_));
    return;
  }
  if (dirty.lo > roi_lo_) {
    std::memcpy(out + roi_lo_, flat_row(roi_lo_) + roi_lo_,
                static_cast<std::size_t>(dirty.lo - roi_lo_));
  }
  if (dirty.hi < roi_hi_) {
    std::memcpy(out + dirty.hi, flat_row(dirty.hi) + dirty.hi,
                static_cast<std::size_t>(roi_hi_ - dirty.hi));
  }
  composite(sc, y, dirty, offset, out);
}

void Renderer::composite(const Scene& sc, int y, Span dirty, std::uint32_t offset,
                         std::uint8_t* out) noexcept {
  const int dirty_lo = dirty.lo;
  const int dirty_hi = dirty.hi;
  const auto bg = static_cast<double>(sensor_.background_grey);
  const auto tg = static_cast<double>(sensor_.table_grey);
  for (int x = dirty_lo; x < dirty_hi; ++x) {
    auto value = static_cast<float>(bg);
    if (sc.table.enabled) {
      const double coverage = edge_fraction(table_edge_, x, y);
      value = static_cast<float>(bg + coverage * (tg - bg));
    }
    base_[static_cast<std::size_t>(x)] = value;
  }
  const auto lo = static_cast<std::size_t>(dirty_lo);
  const auto hi = static_cast<std::size_t>(dirty_hi);
  // Layers are blurred one by one: the grain's coverage-weighted contrast and the
  // tweezers' coverage are each averaged over the samples, then the tweezers are laid over
  // the blurred grain. Without blur this is exact compositing; with blur it treats the two
  // motions as independent where both partly cover one pixel (a thin seam when they meet),
  // and spares copying the whole row for every sample.
  std::fill(disc_sum_.begin() + dirty_lo, disc_sum_.begin() + dirty_hi, 0.0f);
  std::fill(cover_sum_.begin() + dirty_lo, cover_sum_.begin() + dirty_hi, 0.0f);
  for (int k = 0; k < disc_samples_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (disc_spans_[i].lo < disc_spans_[i].hi) shade_disc(k, y, disc_spans_[i]);
  }
  for (int k = 0; k < tweezers_samples_; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (tweezers_spans_[i].lo < tweezers_spans_[i].hi) shade_tweezers(k, y, tweezers_spans_[i]);
  }
  const float disc_scale = 1.0f / static_cast<float>(disc_samples_);
  const float cover_scale = 1.0f / static_cast<float>(tweezers_samples_);
  const float tweezers = tweezers_grey_;
  // Restrict-qualified: the byte stores could otherwise alias the float rows, which
  // keeps the compiler from vectorising the loop.
  const float* __restrict base = base_.data();
  const float* __restrict disc = disc_sum_.data();
  const float* __restrict cover = cover_sum_.data();
  const std::int16_t* __restrict noise = noise_.samples() + offset;
  std::uint8_t* __restrict pixels = out;
  for (std::size_t x = lo; x < hi; ++x) {
    const float under = base[x] + disc[x] * disc_scale;
    const float signal = under + cover[x] * cover_scale * (tweezers - under);
    const int grey = static_cast<int>(signal + 0.5f) + noise[x];
    pixels[x] = static_cast<std::uint8_t>(std::clamp(grey, 0, 255));
  }
}

void Renderer::render(const Scene& scene, std::span<std::uint8_t> out) {
  if (const std::string e = check_scene(scene, sensor_); !e.empty()) throw RenderError(e);
  const auto needed =
      static_cast<std::size_t>(scene.roi.width) * static_cast<std::size_t>(scene.roi.height);
  if (out.size() < needed) {
    throw RenderError("render: output buffer of " + std::to_string(out.size()) +
                      " bytes is smaller than the ROI (" + std::to_string(needed) + ")");
  }
  prepare(scene);
  if (scene.disc.enabled) {
    lit_grey_ = scene.disc.lit_grey;
    shadow_grey_ = scene.disc.shadow_grey;
  }
  tweezers_grey_ = static_cast<float>(scene.tweezers.grey);
  for (int row = 0; row < scene.roi.height; ++row) {
    render_row(
        scene, scene.roi.y + row,
        out.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(scene.roi.width));
  }
}

}  // namespace tweezers::sim_render
