#pragma once
// Exact area coverage of one pixel by the renderer's primitives. Pixels are unit squares;
// callers pass coordinates relative to whatever origin suits them. These are the only
// anti-aliasing the renderer does: no supersampling, so an edge's sub-pixel position is
// carried by the grey level of the pixels it crosses.
#include <array>

namespace tweezers::sim_render {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// Fraction of the unit square centred at the origin where n . q < t, for a unit normal
// (nx, ny). Exact: n . q of a uniform point in the square has a trapezoidal density.
double halfplane_fraction(double t, double nx, double ny) noexcept;

// Area of the disc of radius r centred at the origin inside [x0, x1] x [y0, y1]
// (x0 <= x1, y0 <= y1). Exact, by integrating the circle's chord in closed form.
double disc_box_area(double x0, double x1, double y0, double y1, double r) noexcept;

// One pixel row y0 <= y <= y1 of a disc of radius r centred at the origin, set up so that
// the area left of x, F(x), costs at most one arcsine per chord line: a pixel's coverage
// is F(x1) - F(x0) and neighbours share their common boundary.
struct DiscRow {
  double r = 0.0;
  int lines = 0;          // 2, or 3 when the row straddles the centre
  double h[3] = {};       // chord lines y = h (h >= 0, mirrored below the centre)
  double half[3] = {};    // half-chord of each line: it meets the circle at x = +-half
  double weight[3] = {};  // +1 / -1 / +2: how each line's cap adds up to the row band
  double start[3] = {};   // the antiderivative at x = -half, so F(-infinity) = 0
};
DiscRow make_disc_row(double r, double y0, double y1) noexcept;
double disc_row_area_left_of(const DiscRow& row, double x) noexcept;

// A convex polygon with its edges as outward half-planes: a point p is inside when
// n . p - c < 0 for every edge. footprint is the half-extent of a unit pixel along n.
// A straight edge as the half-plane n . p - c < 0 (n unit), with what
// halfplane_fraction() needs precomputed, since edges are tested at many pixels.
struct Edge {
  double nx = 0.0;
  double ny = 0.0;
  double c = 0.0;
  double footprint = 0.0;   // half-extent of a unit pixel along n: (|nx| + |ny|) / 2
  double flat = 0.0;        // (max - min of |nx|, |ny|) / 2: where the fraction is linear
  double inv_major = 0.0;   // 1 / max(|nx|, |ny|)
  double inv_corner = 0.0;  // 1 / (2 |nx| |ny|), 0 for an axis-aligned edge
  double inv_nx = 0.0;      // 1 / nx, 0 for a horizontal edge (nx == 0)
};

Edge make_edge(double nx, double ny, double c) noexcept;

// Fraction of the pixel centred at (px, py) inside the edge's half-plane.
inline double edge_fraction(const Edge& e, double px, double py) noexcept {
  const double t = e.c - e.nx * px - e.ny * py;
  if (t <= -e.footprint) return 0.0;
  if (t >= e.footprint) return 1.0;
  if (t < -e.flat) {
    const double d = t + e.footprint;
    return d * d * e.inv_corner;
  }
  if (t > e.flat) {
    const double d = e.footprint - t;
    return 1.0 - d * d * e.inv_corner;
  }
  return 0.5 + t * e.inv_major;
}

struct ConvexPolygon {
  static constexpr int kMaxVertices = 8;
  using Edge = sim_render::Edge;
  std::array<Point, kMaxVertices> vertex{};
  // d x / d y along edge i (vertex i to i + 1), 0 for a horizontal edge: row extents
  // without divisions.
  std::array<double, kMaxVertices> dx_dy{};
  std::array<Edge, kMaxVertices> edge{};
  int count = 0;
};

// Builds the polygon from vertices in either winding order. Returns false (and leaves
// out unspecified) when there are fewer than 3 or more than kMaxVertices vertices, an edge
// is degenerate, or the outline is not strictly convex.
bool make_convex_polygon(const Point* vertices, int count, ConvexPolygon& out) noexcept;

// Area of the polygon inside the box (Sutherland-Hodgman clip, then the shoelace sum).
double polygon_box_area(const ConvexPolygon& poly, double x0, double x1, double y0,
                        double y1) noexcept;

// Coverage of the pixel centred at (px, py): 0 or 1 away from the outline, the exact
// half-plane fraction where one edge crosses the pixel, the exact clipped area where two
// or more do (near a vertex, e.g. the tweezers' point).
double polygon_pixel_coverage(const ConvexPolygon& poly, double px, double py) noexcept;

// The edges whose segments meet the band y0 <= y <= y1, written to `edges` (room for
// kMaxVertices); returns how many. For a pixel inside that band only these edges matter:
// a point of the band outside the polygon is outside one of them (convexity). Only for
// bands the polygon meets (polygon_band_extent() true): otherwise no edge is listed.
int polygon_band_edges(const ConvexPolygon& poly, double y0, double y1, int* edges) noexcept;

// polygon_band_edges() and polygon_band_extent() in one pass; returns the edge count, 0
// when the polygon misses the band.
int polygon_band(const ConvexPolygon& poly, double y0, double y1, int* edges, double& x_min,
                 double& x_max) noexcept;

// polygon_pixel_coverage() testing only the given edges (from polygon_band_edges() for
// the pixel's row): the same result, with fewer edges to test on a long thin outline.
double polygon_pixel_coverage(const ConvexPolygon& poly, const int* edges, int edge_count,
                              double px, double py) noexcept;

// The x-extent of the polygon within the band y0 <= y <= y1; false when they do not meet.
bool polygon_band_extent(const ConvexPolygon& poly, double y0, double y1, double& x_min,
                         double& x_max) noexcept;

}  // namespace tweezers::sim_render
