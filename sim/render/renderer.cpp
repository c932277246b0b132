#include "sim/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string_view>

namespace tweezers::sim_render {
namespace {

// Half the diagonal of a unit pixel: farther than this from an edge, a pixel is fully in
// or fully out of a disc.
constexpr double kHalfDiagonal = 0.70710678118654752 + 1e-9;
// Coordinates beyond this are surely a bug upstream, and would overflow column indices.
constexpr double kMaxCoordinate = 1e6;
constexpr double kMaxSpeed = 1e7;  // px/s

// Field names are string_views so that checking a good scene allocates nothing; the
// message is only built for a bad one.
std::string describe(std::string_view field, double value, std::string_view rule) {
  std::ostringstream s;
  s << field << " = " << value << ": " << rule;
  return s.str();
}

bool in_range(double x, double lo, double hi) {
  return std::isfinite(x) && x >= lo && x <= hi;
}

std::string check_coordinate(std::string_view field, double x) {
  if (!in_range(x, -kMaxCoordinate, kMaxCoordinate)) {
    return describe(field, x, "must be a finite pixel coordinate within +-1e6");
  }
  return {};
}

std::string check_speed(std::string_view field, double x) {
  if (!in_range(x, -kMaxSpeed, kMaxSpeed)) {
    return describe(field, x, "must be a finite image velocity within +-1e7 px/s");
  }
  return {};
}

std::string check_grey(std::string_view field, double x) {
  if (!in_range(x, 0.0, 255.0)) return describe(field, x, "must be a grey level in [0, 255]");
  return {};
}

// Pixel columns whose squares can meet the extent [x_min, x_max] (pixel i spans
// [i - 0.5, i + 0.5]), clipped to [lo, hi).
void columns(double x_min, double x_max, int lo, int hi, int& first, int& end) {
  const double a = std::floor(x_min + 0.5);
  const double b = std::floor(x_max + 0.5) + 1.0;
  first = static_cast<int>(std::clamp(a, static_cast<double>(lo), static_cast<double>(hi)));
  end = static_cast<int>(std::clamp(b, static_cast<double>(lo), static_cast<double>(hi)));
}

}  // namespace

std::string check_sensor(const SensorConfig& s) {
  if (s.width < 1 || s.width > kMaxWidth) {
    return describe("sensor.width", s.width, "must be 1.." + std::to_string(kMaxWidth) + " px");
  }
  if (s.height < 1 || s.height > kMaxHeight) {
    return describe("sensor.height", s.height, "must be 1.." + std::to_string(kMaxHeight) + " px");
  }
  if (!in_range(s.noise_sigma, 0.0, 50.0)) {
    return describe("sensor.noise_sigma", s.noise_sigma, "must be in [0, 50] grey levels");
  }
  if (!in_range(s.blur_step_px, 0.01, 10.0)) {
    return describe("sensor.blur_step_px", s.blur_step_px, "must be in [0.01, 10] px");
  }
  return {};
}

bool tweezers_outline(const Tweezers& tw, Point tip, Point grip, ConvexPolygon& out) {
  const double dx = tip.x - grip.x;
  const double dy = tip.y - grip.y;
  const double length = std::hypot(dx, dy);
  if (!(length > tw.point_length)) return false;
  const double ax = dx / length;
  const double ay = dy / length;
  const double nx = -ay;
  const double ny = ax;
  const Point shoulder{tip.x - ax * tw.point_length, tip.y - ay * tw.point_length};
  const Point v[5] = {
      {grip.x + nx * tw.grip_half_width, grip.y + ny * tw.grip_half_width},
      {shoulder.x + nx * tw.tip_half_width, shoulder.y + ny * tw.tip_half_width},
      tip,
      {shoulder.x - nx * tw.tip_half_width, shoulder.y - ny * tw.tip_half_width},
      {grip.x - nx * tw.grip_half_width, grip.y - ny * tw.grip_half_width},
  };
  return make_convex_polygon(v, 5, out);
}

std::string check_scene(const Scene& sc, const SensorConfig& sensor) {
  const Roi& r = sc.roi;
  if (r.width < 1 || r.height < 1 || r.x < 0 || r.y < 0 || r.x > sensor.width - r.width ||
      r.y > sensor.height - r.height) {
    std::ostringstream s;
    s << "scene.roi = " << r.width << "x" << r.height << " at (" << r.x << ", " << r.y
      << "): must be non-empty and inside the " << sensor.width << "x" << sensor.height
      << " sensor";
    return s.str();
  }
  if (!in_range(sc.exposure_s, 0.0, 0.1)) {
    return describe("scene.exposure_s", sc.exposure_s, "must be in [0, 0.1] s");
  }
  std::string e;
  if (sc.table.enabled) {
    if (!(e = check_coordinate("scene.table.u0", sc.table.u0)).empty()) return e;
    if (!(e = check_coordinate("scene.table.v0", sc.table.v0)).empty()) return e;
    if (!(e = check_coordinate("scene.table.u1", sc.table.u1)).empty()) return e;
    if (!(e = check_coordinate("scene.table.v1", sc.table.v1)).empty()) return e;

    if (!(std::abs(sc.table.u1 - sc.table.u0) > 1e-6)) {
      return describe("scene.table.u1", sc.table.u1,
                      "must differ from u0 (the edge is a "
                      "line across the image, not vertical)");
    }
  }
  if (sc.disc.enabled) {
    const Disc& d = sc.disc;
    if (!(e = check_coordinate("scene.disc.u", d.u)).empty()) return e;
    if (!(e = check_coordinate("scene.disc.v", d.v)).empty()) return e;
    if (!in_range(d.radius, 0.5, 200.0)) {
      return describe("scene.disc.radius", d.radius, "must be in [0.5, 200] px");
    }
    if (!(e = check_speed("scene.disc.du", d.du)).empty()) return e;
    if (!(e = check_speed("scene.disc.dv", d.dv)).empty()) return e;
    if (!(e = check_grey("scene.disc.lit_grey", d.lit_grey)).empty()) return e;
    if (!(e = check_grey("scene.disc.shadow_grey", d.shadow_grey)).empty()) return e;
    const double norm =
        std::sqrt(d.light_x * d.light_x + d.light_y * d.light_y + d.light_z * d.light_z);
    if (!std::isfinite(norm) || norm < 1e-9) {
      return describe("scene.disc.light", norm, "the light direction must be finite, non-zero");
    }
  }
  if (sc.tweezers.enabled) {
    const Tweezers& t = sc.tweezers;
    if (!(e = check_coordinate("scene.tweezers.tip_u", t.tip_u)).empty()) return e;
    if (!(e = check_coordinate("scene.tweezers.tip_v", t.tip_v)).empty()) return e;
    if (!(e = check_coordinate("scene.tweezers.grip_u", t.grip_u)).empty()) return e;
    if (!(e = check_coordinate("scene.tweezers.grip_v", t.grip_v)).empty()) return e;
    if (!(e = check_speed("scene.tweezers.tip_du", t.tip_du)).empty()) return e;
    if (!(e = check_speed("scene.tweezers.tip_dv", t.tip_dv)).empty()) return e;
    if (!(e = check_speed("scene.tweezers.grip_du", t.grip_du)).empty()) return e;
    if (!(e = check_speed("scene.tweezers.grip_dv", t.grip_dv)).empty()) return e;
    if (!in_range(t.grip_half_width, 0.01, 1000.0)) {
      return describe("scene.tweezers.grip_half_width", t.grip_half_width,
                      "must be in [0.01, 1000] px");
    }
    if (!in_range(t.tip_half_width, 0.01, 1000.0)) {
      return describe("scene.tweezers.tip_half_width", t.tip_half_width,
                      "must be in [0.01, 1000] px");
    }
    if (!in_range(t.point_length, 0.01, 1000.0)) {
      return describe("scene.tweezers.point_length", t.point_length,
                      "must be in [0.01, 1000] px (a pointed tip, so the tip is the "
                      "silhouette's extreme point)");
    }
    if (!(e = check_grey("scene.tweezers.grey", t.grey)).empty()) return e;
    const double length = std::hypot(t.tip_u - t.grip_u, t.tip_v - t.grip_v);
    if (!(length > t.point_length)) {
      return describe("scene.tweezers", length,
                      "tip-to-grip length must exceed point_length (" +
                          std::to_string(t.point_length) + " px)");
    }
    ConvexPolygon poly;
    if (!tweezers_outline(t, {t.tip_u, t.tip_v}, {t.grip_u, t.grip_v}, poly)) {
      return describe("scene.tweezers.tip_half_width", t.tip_half_width,
                      "the outline is not convex: the point flares out (make point_length "
                      "shorter or tip_half_width closer to grip_half_width)");
    }
  }
  return {};
}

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

void Renderer::prepare(const Scene& sc) {
  const double t_exp = sc.exposure_s;
  // Each layer gets as many samples as its own travel needs: a still hand costs one
  // tweezers sample however fast the grain is, and the other way round.
  const auto samples_for = [&](double speed) {
    return std::clamp(static_cast<int>(std::ceil(speed * t_exp / sensor_.blur_step_px)), 1,
                      kMaxBlurSamples);
  };
  disc_samples_ = sc.disc.enabled ? samples_for(std::hypot(sc.disc.du, sc.disc.dv)) : 1;
  tweezers_samples_ =
      sc.tweezers.enabled
          ? samples_for(std::max(std::hypot(sc.tweezers.tip_du, sc.tweezers.tip_dv),
                                 std::hypot(sc.tweezers.grip_du, sc.tweezers.grip_dv)))
          : 1;
  roi_lo_ = sc.roi.x;
  roi_hi_ = sc.roi.x + sc.roi.width;

  // Midpoints of equal sub-intervals: for linear motion the average position is the
  // mid-exposure one, so the blurred centroid is not biased.
  if (sc.disc.enabled) {
    for (int k = 0; k < disc_samples_; ++k) {
      const double t = t_exp * (k + 0.5) / disc_samples_;
      disc_[static_cast<std::size_t>(k)] = {sc.disc.u + sc.disc.du * t, sc.disc.v + sc.disc.dv * t};
    }
  }
  if (sc.tweezers.enabled) {
    const Tweezers& tw = sc.tweezers;
    for (int k = 0; k < tweezers_samples_; ++k) {
      const double t = t_exp * (k + 0.5) / tweezers_samples_;
      const auto i = static_cast<std::size_t>(k);
      const Point tip{tw.tip_u + tw.tip_du * t, tw.tip_v + tw.tip_dv * t};
      const Point grip{tw.grip_u + tw.grip_du * t, tw.grip_v + tw.grip_dv * t};
      if (!tweezers_outline(tw, tip, grip, tweezers_[i])) {
        throw RenderError(
            "scene.tweezers: the outline is not convex (or shorter than "
            "point_length) at blur sample " +
            std::to_string(k) + " of " + std::to_string(tweezers_samples_) +
            ": the tip and grip velocities fold it during the exposure");
      }
      const ConvexPolygon& poly = tweezers_[i];
      tweezers_top_[i] = std::numeric_limits<double>::infinity();
      tweezers_bottom_[i] = -std::numeric_limits<double>::infinity();
      for (int j = 0; j < poly.count; ++j) {
        const Point& p = poly.vertex[static_cast<std::size_t>(j)];
        tweezers_top_[i] = std::min(tweezers_top_[i], p.y);
        tweezers_bottom_[i] = std::max(tweezers_bottom_[i], p.y);
      }
    }
  }
  tweezers_top_all_ = *std::min_element(tweezers_top_, tweezers_top_ + tweezers_samples_);
  tweezers_bottom_all_ = *std::max_element(tweezers_bottom_, tweezers_bottom_ + tweezers_samples_);
  if (sc.disc.enabled) {
    disc_radius_ = sc.disc.radius;
    const double v_end = sc.disc.v + sc.disc.dv * t_exp;
    disc_top_ = std::min(sc.disc.v, v_end) - sc.disc.radius;
    disc_bottom_ = std::max(sc.disc.v, v_end) + sc.disc.radius;
    const double n =
        std::sqrt(sc.disc.light_x * sc.disc.light_x + sc.disc.light_y * sc.disc.light_y +
                  sc.disc.light_z * sc.disc.light_z);
    light_[0] = sc.disc.light_x / n;
    light_[1] = sc.disc.light_y / n;
    light_[2] = sc.disc.light_z / n;
  }
  if (sc.table.enabled) {
    // Outward normal of the table region {v > edge(u)}: pointing to smaller v.
    const double m = (sc.table.v1 - sc.table.v0) / (sc.table.u1 - sc.table.u0);
    const double n = std::sqrt(1.0 + m * m);
    table_edge_ = make_edge(m / n, -1.0 / n, (m * sc.table.u0 - sc.table.v0) / n);
  }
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

void Renderer::render_row(const Scene& sc, int y, std::uint8_t* out_row) {
  const std::uint32_t offset = NoiseTable::row_offset(sc.frame_seed, y);
  int dirty_lo = roi_hi_;
  int dirty_hi = roi_lo_;
  const auto add = [&](Span s) {
    if (s.lo < s.hi) {
      dirty_lo = std::min(dirty_lo, s.lo);
      dirty_hi = std::max(dirty_hi, s.hi);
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
  const auto flat_row = [&](int x) -> const std::uint8_t* {
    const bool on_table = sc.table.enabled && te.nx * x + row_term < 0.0;
    return (on_table ? table_row_ : background_row_).data() + offset;
  };
  std::uint8_t* out = out_row - roi_lo_;  // indexed by sensor column
  if (dirty_lo >= dirty_hi) {
    std::memcpy(out + roi_lo_, flat_row(roi_lo_) + roi_lo_,
                static_cast<std::size_t>(roi_hi_ - roi_lo_));
    return;
  }
  if (dirty_lo > roi_lo_) {
    std::memcpy(out + roi_lo_, flat_row(roi_lo_) + roi_lo_,
                static_cast<std::size_t>(dirty_lo - roi_lo_));
  }
  if (dirty_hi < roi_hi_) {
    std::memcpy(out + dirty_hi, flat_row(dirty_hi) + dirty_hi,
                static_cast<std::size_t>(roi_hi_ - dirty_hi));
  }

  const auto bg = static_cast<double>(sensor_.background_grey);
  const auto tg = static_cast<double>(sensor_.table_grey);
  for (int x = dirty_lo; x < dirty_hi; ++x) {
    auto value = static_cast<float>(bg);
    if (sc.table.enabled) {
      const double coverage = edge_fraction(te, x, y);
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
