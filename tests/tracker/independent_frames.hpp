#pragma once
// A second frame source for the tracker's tests and benchmark, written apart from the
// simulator's renderer (sim/render) and sharing none of its code or models, so that the
// tracker is judged on frames it was never tuned on:
// - the target is a Lambertian sphere with a specular lobe under an oblique light (the
//   renderer draws a two-level shaded disc), over a background with a lighting gradient;
// - the tweezers are one dark wedge (a straight taper from a sharp apex to a shaft of
//   constant width, the renderer's is a pentagon with a short point), entering from the
//   left or the right border at any angle, slightly shaded across;
// - coverage by 8x8 supersampling near edges, motion blur by time samples over the
//   exposure, an optical Gaussian blur, a few small bright specks, and sensor noise from
//   its own generator.
// The truth is exact: the disc's centre and the wedge's apex (the silhouette's extreme
// point along its long axis: the tracker's tip) at any time.
#include <array>
#include <cstdint>
#include <vector>

#include "services/tracker/image.hpp"

namespace tweezers::tracker::testing {

// A point moving along a parabola; units are px and frames (t = frame index, continuous).
struct Parabola {
  double u0 = 640.0, v0 = 512.0;  // at t = 0
  double du = 0.0, dv = 0.0;      // px/frame at t = 0
  double au = 0.0, av = 0.0;      // px/frame^2
  double u(double t) const { return u0 + du * t + 0.5 * au * t * t; }
  double v(double t) const { return v0 + dv * t + 0.5 * av * t * t; }
  double vel_u(double t) const { return du + au * t; }
  double vel_v(double t) const { return dv + av * t; }
};

struct SequenceConfig {
  int width = 1280;
  int height = 1024;
  double period_s = 0.001;     // frame period
  double exposure_s = 0.0003;  // motion blur over this much of each period
  std::uint64_t seed = 1;

  // Background: grey at the frame's centre, plus a linear lighting gradient.
  double background = 92.0;
  double gradient_u = 0.012;  // grey levels per px
  double gradient_v = -0.008;

  bool disc = true;
  Parabola path;
  double radius = 11.0;
  double ambient = 140.0;  // the sphere's unlit level
  double diffuse = 75.0;
  double specular = 45.0;
  double shininess = 25.0;
  // Toward the light (z: the camera): near-coaxial, as a microscope's ring or coaxial light.
  // More oblique light biases the tracker's disc (tests/tracker: ObliqueLight).
  double light_x = -0.05, light_y = -0.04, light_z = 1.0;

  // The tweezers: a dark wedge whose apex sits gap_px beyond the disc's edge, pointing at
  // the disc's centre, wobbling by +-wobble_px. from_right: enters from the right border.
  bool tweezers = true;
  bool from_right = true;
  double angle_deg = 12.0;  // the long axis' tilt from the horizontal (positive: apex lower)
  double gap_px = 25.0;
  double shaft_half_width = 8.0;
  double taper_half_angle_deg = 12.0;  // the point's half-angle
  double grey = 28.0;                  // along the midline; the edges are a little lighter
  double wobble_px = 3.0;
  double wobble_period_u = 19.0;  // frames
  double wobble_period_v = 29.0;

  double optics_sigma = 0.55;  // Gaussian blur of the lens [px]
  double noise_sigma = 2.0;
  int specks = 5;
};

struct PointTruth {
  double u = 0.0, v = 0.0;    // full-frame pixels, pixel centres at integers
  double du = 0.0, dv = 0.0;  // px/s
};

struct IndependentFrame {
  std::vector<std::uint8_t> pixels;
  int width = 0;
  int height = 0;
  std::uint64_t stamp_ns = 0;  // exposure start
  std::uint32_t exposure_us = 0;
  PointTruth target_start, target_mid;  // at the exposure's start and middle
  PointTruth tip_start, tip_mid;
  double axis_u = 0.0, axis_v = 0.0;  // unit long axis toward the apex
  ImageView view() const { return ImageView{pixels.data(), width, height, width, 0, 0}; }
};

class IndependentSequence {
 public:
  explicit IndependentSequence(const SequenceConfig& config);
  // Frame k (exposure from t = k to k + exposure / period); the same k gives the same bytes.
  IndependentFrame frame(int k) const;
  PointTruth target_at(double t) const;
  PointTruth tip_at(double t) const;
  const SequenceConfig& config() const { return c_; }

 private:
  void axis(double& ax, double& ay) const;
  void draw_objects(double t0, double t1, std::vector<float>& buf, int& x0, int& y0, int& x1,
                    int& y1) const;
  double shade_point(double x, double y, double cu, double cv, double tu, double tv, double base,
                     bool& covered) const;
  // The sum of shade_point over kSuper^2 points spread evenly over pixel (x, y).
  double supersample(double x, double y, double cu, double cv, double tu, double tv,
                     double base) const;

  SequenceConfig c_;
  double ax_ = 1.0, ay_ = 0.0;        // unit long axis toward the apex
  double cos_h_ = 1.0, sin_h_ = 0.0;  // of the taper's half-angle
  std::array<double, 3> light_{}, half_{};
  std::vector<float> noise_;  // unit-variance Gaussian table
};

}  // namespace tweezers::tracker::testing
