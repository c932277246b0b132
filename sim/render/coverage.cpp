#include "sim/render/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tweezers::sim_render {
namespace {

// Where the line y = h (h >= 0) meets the circle: x = +-section.
double section(double h, double r) noexcept {
  return h < r ? std::sqrt(r * r - h * h) : 0.0;
}

// Antiderivative in x of (sqrt(r^2 - x^2) - h): the area between the circle's upper arc
// and the line y = h.
double chord_integral(double x, double h, double r) noexcept {
  const double root = std::sqrt(std::max(0.0, r * r - x * x));
  return 0.5 * (root * x + r * r * std::asin(std::clamp(x / r, -1.0, 1.0)) - 2.0 * h * x);
}

// Area of the disc inside x0 <= x <= x1, y >= h, for h >= 0.
double area_above(double x0, double x1, double h, double r) noexcept {
  const double s = section(h, r);
  return chord_integral(std::clamp(x1, -s, s), h, r) - chord_integral(std::clamp(x0, -s, s), h, r);
}

double cross(const Point& o, const Point& a, const Point& b) noexcept {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Keeps the part of a polygon with sign * (coordinate - bound) <= 0 along one axis.
int clip_axis(const Point* in, int n, Point* out, bool along_x, double bound,
              double sign) noexcept {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Point& a = in[i];
    const Point& b = in[(i + 1) % n];
    const double da = sign * ((along_x ? a.x : a.y) - bound);
    const double db = sign * ((along_x ? b.x : b.y) - bound);
    if (da <= 0.0) out[m++] = a;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      const double t = da / (da - db);
      out[m++] = Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    }
  }
  return m;
}

}  // namespace

Edge make_edge(double nx, double ny, double c) noexcept {
  const double a = std::max(std::abs(nx), std::abs(ny));
  const double b = std::min(std::abs(nx), std::abs(ny));
  Edge e;
  e.nx = nx;
  e.ny = ny;
  e.c = c;
  e.footprint = 0.5 * (a + b);
  // Below 1e-12 the corner regions are narrower than rounding; treat the edge as axial.
  const bool axial = b < 1e-12;
  e.flat = axial ? e.footprint : 0.5 * (a - b);
  e.inv_major = 1.0 / a;
  e.inv_corner = axial ? 0.0 : 1.0 / (2.0 * a * b);
  e.inv_nx = std::abs(nx) < 1e-12 ? 0.0 : 1.0 / nx;
  return e;
}

double halfplane_fraction(double t, double nx, double ny) noexcept {
  // The edge through the origin with the pixel at (0, 0): t = c - n . p = c.
  return edge_fraction(make_edge(nx, ny, t), 0.0, 0.0);
}

double disc_box_area(double x0, double x1, double y0, double y1, double r) noexcept {
  if (y1 <= 0.0) return disc_box_area(x0, x1, -y1, -y0, r);
  if (y0 < 0.0)
    return area_above(x0, x1, 0.0, r) * 2.0 - area_above(x0, x1, -y0, r) -
           area_above(x0, x1, y1, r);
  return area_above(x0, x1, y0, r) - area_above(x0, x1, y1, r);
}

DiscRow make_disc_row(double r, double y0, double y1) noexcept {
  if (y1 <= 0.0) return make_disc_row(r, -y1, -y0);
  DiscRow row;
  row.r = r;
  // Band area = sum of weight * (cap above line h); caps above y0 minus above y1, or
  // for a band across the centre the two half-discs minus the caps beyond each side.
  const auto add = [&row, r](double h, double weight) {
    const int i = row.lines++;
    row.h[i] = h;
    row.half[i] = section(h, r);
    row.weight[i] = weight;
    row.start[i] = chord_integral(-row.half[i], h, r);
  };
  if (y0 < 0.0) {
    add(0.0, 2.0);
    add(-y0, -1.0);
    add(y1, -1.0);
  } else {
    add(y0, 1.0);
    add(y1, -1.0);
  }
  return row;
}

double disc_row_area_left_of(const DiscRow& row, double x) noexcept {
  double area = 0.0;
  for (int i = 0; i < row.lines; ++i) {
    const double s = row.half[i];
    if (x <= -s) continue;
    // Right of the chord the cap is whole; the antiderivative is odd in x, so the whole
    // cap is -2 * start and needs no arcsine.
    area += row.weight[i] *
            (x >= s ? -2.0 * row.start[i] : chord_integral(x, row.h[i], row.r) - row.start[i]);
  }
  return area;
}

bool make_convex_polygon(const Point* vertices, int count, ConvexPolygon& out) noexcept {
  if (count < 3 || count > ConvexPolygon::kMaxVertices) return false;
  double area2 = 0.0;
  for (int i = 0; i < count; ++i) {
    const Point& a = vertices[i];
    const Point& b = vertices[(i + 1) % count];
    area2 += a.x * b.y - b.x * a.y;
  }
  if (!(std::abs(area2) > 1e-9)) return false;
  const double winding = area2 > 0.0 ? 1.0 : -1.0;
  out.count = count;
  for (int i = 0; i < count; ++i) {
    const Point& a = vertices[i];
    const Point& b = vertices[(i + 1) % count];
    const Point& c = vertices[(i + 2) % count];
    if (!(winding * cross(a, b, c) > 0.0)) return false;
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len = std::hypot(dx, dy);
    if (!(len > 1e-9)) return false;
    // Outward normal: to the right of the edge for counter-clockwise winding (in a
    // y-up sense; the sign flips with the winding, so either order works).
    const double nx = winding * dy / len;
    const double ny = -winding * dx / len;
    const Edge e = make_edge(nx, ny, nx * a.x + ny * a.y);
    out.vertex[static_cast<std::size_t>(i)] = a;
    out.dx_dy[static_cast<std::size_t>(i)] = std::abs(dy) < 1e-12 ? 0.0 : dx / dy;
    out.edge[static_cast<std::size_t>(i)] = e;
  }
  return true;
}

double polygon_box_area(const ConvexPolygon& poly, double x0, double x1, double y0,
                        double y1) noexcept {
  // Each clip adds at most one vertex.
  std::array<Point, ConvexPolygon::kMaxVertices + 4> a{};
  std::array<Point, ConvexPolygon::kMaxVertices + 4> b{};
  int n = poly.count;
  std::copy_n(poly.vertex.begin(), n, a.begin());
  n = clip_axis(a.data(), n, b.data(), true, x0, -1.0);
  n = clip_axis(b.data(), n, a.data(), true, x1, 1.0);
  n = clip_axis(a.data(), n, b.data(), false, y0, -1.0);
  n = clip_axis(b.data(), n, a.data(), false, y1, 1.0);
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Point& p = a[static_cast<std::size_t>(i)];
    const Point& q = a[static_cast<std::size_t>((i + 1) % n)];
    area2 += p.x * q.y - q.x * p.y;
  }
  return 0.5 * std::abs(area2);
}

double polygon_pixel_coverage(const ConvexPolygon& poly, const int* edges, int edge_count,
                              double px, double py) noexcept {
  int crossing = 0;
  int crossing_edge = 0;
  for (int k = 0; k < edge_count; ++k) {
    const auto& e = poly.edge[static_cast<std::size_t>(edges[k])];
    const double s = e.nx * px + e.ny * py - e.c;
    if (s >= e.footprint) return 0.0;
    if (s > -e.footprint) {
      ++crossing;
      crossing_edge = edges[k];
    }
  }
  if (crossing == 0) return 1.0;
  if (crossing == 1) {
    return edge_fraction(poly.edge[static_cast<std::size_t>(crossing_edge)], px, py);
  }
  return polygon_box_area(poly, px - 0.5, px + 0.5, py - 0.5, py + 0.5);
}

double polygon_pixel_coverage(const ConvexPolygon& poly, double px, double py) noexcept {
  constexpr int kAll[ConvexPolygon::kMaxVertices] = {0, 1, 2, 3, 4, 5, 6, 7};
  return polygon_pixel_coverage(poly, kAll, poly.count, px, py);
}

int polygon_band_edges(const ConvexPolygon& poly, double y0, double y1, int* edges) noexcept {
  int n = 0;
  for (int i = 0; i < poly.count; ++i) {
    const double ya = poly.vertex[static_cast<std::size_t>(i)].y;
    const double yb = poly.vertex[static_cast<std::size_t>((i + 1) % poly.count)].y;
    if (std::max(ya, yb) >= y0 && std::min(ya, yb) <= y1) edges[n++] = i;
  }
  return n;
}

int polygon_band(const ConvexPolygon& poly, double y0, double y1, int* edges, double& x_min,
                 double& x_max) noexcept {
  x_min = std::numeric_limits<double>::infinity();
  x_max = -std::numeric_limits<double>::infinity();
  int n = 0;
  for (int i = 0; i < poly.count; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const Point& a = poly.vertex[ii];
    const Point& b = poly.vertex[static_cast<std::size_t>((i + 1) % poly.count)];
    const double lo = std::max(y0, std::min(a.y, b.y));
    const double hi = std::min(y1, std::max(a.y, b.y));
    if (lo > hi) continue;
    edges[n++] = i;
    const double slope = poly.dx_dy[ii];
    double xa = a.x + (lo - a.y) * slope;
    double xb = a.x + (hi - a.y) * slope;
    if (std::abs(b.y - a.y) < 1e-12) {  // horizontal: the whole edge lies in the band
      xa = a.x;
      xb = b.x;
    }
    x_min = std::min({x_min, xa, xb});
    x_max = std::max({x_max, xa, xb});
  }
  return n;
}

bool polygon_band_extent(const ConvexPolygon& poly, double y0, double y1, double& x_min,
                         double& x_max) noexcept {
  x_min = std::numeric_limits<double>::infinity();
  x_max = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < poly.count; ++i) {
    const Point& a = poly.vertex[static_cast<std::size_t>(i)];
    const Point& b = poly.vertex[static_cast<std::size_t>((i + 1) % poly.count)];
    double t0 = 0.0;
    double t1 = 1.0;
    const double dy = b.y - a.y;
    if (std::abs(dy) < 1e-12) {
      if (a.y < y0 || a.y > y1) continue;
    } else {
      double ta = (y0 - a.y) / dy;
      double tb = (y1 - a.y) / dy;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) continue;
    }
    const double xa = a.x + t0 * (b.x - a.x);
    const double xb = a.x + t1 * (b.x - a.x);
    x_min = std::min({x_min, xa, xb});
    x_max = std::max({x_max, xa, xb});
  }
  return x_min <= x_max;
}

}  // namespace tweezers::sim_render
