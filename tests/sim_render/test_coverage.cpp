// The exact-coverage primitives against brute-force integration on a fine grid.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim/render/coverage.hpp"

namespace tweezers::sim_render {
namespace {

// Midpoint rule on an n x n grid over [x0, x1] x [y0, y1].
template <class Inside>
double grid_area(double x0, double x1, double y0, double y1, int n, Inside inside) {
  double count = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = x0 + (x1 - x0) * (i + 0.5) / n;
      const double y = y0 + (y1 - y0) * (j + 0.5) / n;
      if (inside(x, y)) count += 1.0;
    }
  }
  return count / (static_cast<double>(n) * n) * (x1 - x0) * (y1 - y0);
}

TEST(HalfplaneFraction, MatchesGridIntegration) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> offset(-0.8, 0.8);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = angle(rng);
    const double nx = std::cos(a);
    const double ny = std::sin(a);
    const double t = offset(rng);
    const double expected = grid_area(-0.5, 0.5, -0.5, 0.5, 400,
                                      [&](double x, double y) { return nx * x + ny * y < t; });
    EXPECT_NEAR(halfplane_fraction(t, nx, ny), expected, 4e-3) << "angle " << a << " t " << t;
  }
}

TEST(HalfplaneFraction, AxisAlignedIsLinearAndSaturates) {
  EXPECT_DOUBLE_EQ(halfplane_fraction(0.25, 1.0, 0.0), 0.75);
  EXPECT_DOUBLE_EQ(halfplane_fraction(-0.25, 0.0, -1.0), 0.25);
  EXPECT_DOUBLE_EQ(halfplane_fraction(0.9, 0.6, 0.8), 1.0);
  EXPECT_DOUBLE_EQ(halfplane_fraction(-0.9, 0.6, 0.8), 0.0);
}

TEST(DiscBoxArea, WholeDiscAndQuarters) {
  const double r = 3.7;
  EXPECT_NEAR(disc_box_area(-10, 10, -10, 10, r), std::numbers::pi * r * r, 1e-9);
  EXPECT_NEAR(disc_box_area(0, 10, 0, 10, r), std::numbers::pi * r * r / 4.0, 1e-9);
  EXPECT_NEAR(disc_box_area(-10, 0, -10, 10, r), std::numbers::pi * r * r / 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(disc_box_area(4, 5, 4, 5, r), 0.0);
  EXPECT_DOUBLE_EQ(disc_box_area(-0.5, 0.5, -0.5, 0.5, r), 1.0);
}

TEST(DiscBoxArea, MatchesGridIntegrationOnRimPixels) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> radius(0.6, 30.0);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> jitter(-0.7, 0.7);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = radius(rng);
    const double a = angle(rng);
    const double cx = (r + jitter(rng)) * std::cos(a);
    const double cy = (r + jitter(rng)) * std::sin(a);
    const double expected = grid_area(cx - 0.5, cx + 0.5, cy - 0.5, cy + 0.5, 400,
                                      [&](double x, double y) { return x * x + y * y < r * r; });
    EXPECT_NEAR(disc_box_area(cx - 0.5, cx + 0.5, cy - 0.5, cy + 0.5, r), expected, 4e-3)
        << "r " << r << " at " << cx << ", " << cy;
  }
}

TEST(DiscRow, DifferencesAreTheBoxAreas) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> radius(0.6, 40.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double r = radius(rng);
    const double y0 = unit(rng) * (r + 1.0);
    const DiscRow row = make_disc_row(r, y0, y0 + 1.0);
    const double x0 = unit(rng) * (r + 1.0);
    const double width = 0.5 * (unit(rng) + 1.0) * r;
    EXPECT_NEAR(disc_row_area_left_of(row, x0 + width) - disc_row_area_left_of(row, x0),
                disc_box_area(x0, x0 + width, y0, y0 + 1.0, r), 1e-9)
        << "r " << r << " y0 " << y0 << " x0 " << x0;
  }
  const DiscRow middle = make_disc_row(2.0, -0.5, 0.5);
  EXPECT_DOUBLE_EQ(disc_row_area_left_of(middle, -5.0), 0.0);
  EXPECT_NEAR(disc_row_area_left_of(middle, 5.0), disc_box_area(-5, 5, -0.5, 0.5, 2.0), 1e-12);
}

TEST(ConvexPolygon, RefusesDegenerateAndConcaveOutlines) {
  ConvexPolygon poly;
  const Point line[3] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_FALSE(make_convex_polygon(line, 3, poly));
  const Point dart[4] = {{0, 0}, {4, 0}, {1, 1}, {0, 4}};
  EXPECT_FALSE(make_convex_polygon(dart, 4, poly));
  const Point two[2] = {{0, 0}, {1, 1}};
  EXPECT_FALSE(make_convex_polygon(two, 2, poly));
  const Point square[4] = {{0, 0}, {0, 2}, {2, 2}, {2, 0}};  // clockwise in y-up terms
  EXPECT_TRUE(make_convex_polygon(square, 4, poly));
  EXPECT_NEAR(polygon_box_area(poly, -5, 5, -5, 5), 4.0, 1e-12);
  EXPECT_NEAR(polygon_box_area(poly, 1, 5, 1, 1.5), 0.5, 1e-12);
}

TEST(ConvexPolygon, PixelCoveragesSumToTheAreaAndMatchTheGrid) {
  // A thin tilted sliver with a sharp point: most pixels are crossed by two edges.
  const Point v[4] = {{2.3, 1.1}, {17.8, 6.4}, {18.9, 7.9}, {3.1, 2.6}};
  ConvexPolygon poly;
  ASSERT_TRUE(make_convex_polygon(v, 4, poly));
  const double area = polygon_box_area(poly, -100, 100, -100, 100);
  double sum = 0.0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 21; ++x) {
      const double c = polygon_pixel_coverage(poly, x, y);
      const double expected = polygon_box_area(poly, x - 0.5, x + 0.5, y - 0.5, y + 0.5);
      EXPECT_NEAR(c, expected, 1e-9) << "pixel " << x << ", " << y;
      sum += c;
    }
  }
  EXPECT_NEAR(sum, area, 1e-9);
}

TEST(ConvexPolygon, BandEdgesGiveTheSameCoverageAsAllEdges) {
  const Point v[5] = {{10.2, 3.1}, {60.7, 28.4}, {64.3, 33.9}, {57.5, 32.2}, {5.4, 12.8}};
  ConvexPolygon poly;
  ASSERT_TRUE(make_convex_polygon(v, 5, poly));
  for (int y = 0; y < 40; ++y) {
    double lo = 0.0;
    double hi = 0.0;
    if (!polygon_band_extent(poly, y - 0.5, y + 0.5, lo, hi)) continue;  // row misses it
    int edges[ConvexPolygon::kMaxVertices];
    const int n = polygon_band_edges(poly, y - 0.5, y + 0.5, edges);
    EXPECT_LE(n, 4);
    for (int x = 0; x < 70; ++x) {
      ASSERT_NEAR(polygon_pixel_coverage(poly, edges, n, x, y), polygon_pixel_coverage(poly, x, y),
                  1e-9)
          << "pixel " << x << ", " << y;
    }
  }
}

TEST(ConvexPolygon, BandExtent) {
  const Point tri[3] = {{0, 0}, {10, 0}, {0, 10}};
  ConvexPolygon poly;
  ASSERT_TRUE(make_convex_polygon(tri, 3, poly));
  double lo = 0.0;
  double hi = 0.0;
  ASSERT_TRUE(polygon_band_extent(poly, 4.0, 5.0, lo, hi));
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 6.0, 1e-12);
  EXPECT_FALSE(polygon_band_extent(poly, 11.0, 12.0, lo, hi));
}

}  // namespace
}  // namespace tweezers::sim_render
