#pragma once
// What the renderer draws, as plain data in IMAGE coordinates (full-sensor pixels), so the
// renderer knows nothing of the world: the sim projects the grain and the tweezers with
// model/'s camera and hands the result over.
//
// Conventions (the same as OpenCV's, so a tracker's cv::moments() agrees with the truth):
// - u grows to the right, v grows downward; pixel (i, j) is the square
//   [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5], so its centre is the integer point (i, j).
// - Positions are those at the START of the exposure (Frame.trace.exposure_ns); velocities
//   (px/s) move them during the exposure, so a blurred disc's centroid lies at
//   u + du * exposure_s / 2.
// - Occlusion: the table is behind everything, the grain in front of the table, the
//   tweezers in front of the grain (when grasped the grain sits between the two tips, which
//   overlap in this side view, so the near arm hides it).
#include <cstdint>

namespace tweezers::sim_render {

// Largest frame the Frame message carries (idl FRAME_MAX_WIDTH / FRAME_MAX_HEIGHT).
inline constexpr int kMaxWidth = 1280;
inline constexpr int kMaxHeight = 1024;

// The camera's sensor and the constant scene around the moving parts: validated once when
// the Renderer is built (noise tables are precomputed from it), immutable afterwards.
struct SensorConfig {
  int width = kMaxWidth;  // full sensor, 1..kMaxWidth
  int height = kMaxHeight;
  double noise_sigma = 0.0;           // grey levels, 0..50; Gaussian, added after shading
  std::uint64_t noise_seed = 1;       // seeds the noise table (per-frame seeds pick rows of it)
  std::uint8_t background_grey = 90;  // the mid-grey backdrop
  std::uint8_t table_grey = 70;       // the table surface, when a TableEdge is enabled
  // Motion blur averages the scene at sample times spread over the exposure, as many as it
  // takes for no part to move more than this between samples (at most kMaxBlurSamples).
  // One pixel is enough: a pixel's box-filtered edge shifted in 1 px steps sums to a smooth
  // ramp, and the samples' mean position is the mid-exposure one whatever their number.
  double blur_step_px = 1.0;

  bool operator==(const SensorConfig&) const = default;
};

inline constexpr int kMaxBlurSamples = 64;

// The table seen edge-on (plane case): everything below the line through (u0, v0) and
// (u1, v1), i.e. at larger v, is the table surface. u0 != u1.
struct TableEdge {
  bool enabled = false;
  double u0 = 0.0;
  double v0 = 0.0;
  double u1 = 1.0;
  double v1 = 0.0;
};

// The grain: a sphere seen as a disc, shaded like a Lambertian ball,
//   grey = shadow_grey + (lit_grey - shadow_grey) * max(0, n . light).
// The default light comes from the camera (a ring light), which keeps the shading
// rotationally symmetric so the intensity centroid is the true centre; an off-axis light
// moves the centroid toward the light, as it would on a real ball.
struct Disc {
  bool enabled = false;
  double u = 0.0;  // centre at the start of the exposure, px
  double v = 0.0;
  double radius = 10.0;  // px, 0.5 .. 200
  double du = 0.0;       // image velocity, px/s
  double dv = 0.0;
  double lit_grey = 220.0;
  double shadow_grey = 120.0;
  // Direction toward the light in image axes (x right, y down, z toward the camera);
  // need not be unit length but must not be zero.
  double light_x = 0.0;
  double light_y = 0.0;
  double light_z = 1.0;
};

// The tweezers' silhouette: both arms overlap in the side view into one dark tapered shape,
// from the grip end (wide) to a pointed tip. The outline is the convex pentagon
//   grip + n * grip_half_width, shoulder + n * tip_half_width, tip,
//   shoulder - n * tip_half_width, grip - n * grip_half_width
// with shoulder = tip - axis * point_length, so `tip` is the one extreme point of the
// silhouette along its long axis: the projected `tweezers_tip`.
struct Tweezers {
  bool enabled = false;
  double tip_u = 0.0;  // px, at the start of the exposure
  double tip_v = 0.0;
  double grip_u = 0.0;  // the wide end, usually where the fingers hold them (may be off-frame)
  double grip_v = 0.0;
  double tip_du = 0.0;  // px/s; the outline is rebuilt from tip and grip at each blur sample
  double tip_dv = 0.0;
  double grip_du = 0.0;
  double grip_dv = 0.0;
  double grip_half_width = 12.0;  // px
  double tip_half_width = 3.0;    // px, at the shoulder
  double point_length = 6.0;      // px, shoulder to tip
  double grey = 25.0;
};

// The part of the sensor read out: origin and size in full-sensor pixels, inside the
// sensor. The output buffer holds width * height bytes, stride == width.
struct Roi {
  int x = 0;
  int y = 0;
  int width = kMaxWidth;
  int height = kMaxHeight;
};

// One frame's worth of moving scene.
struct Scene {
  Roi roi;
  double exposure_s = 0.0;       // 0 = no motion blur; at most 0.1 s
  std::uint64_t frame_seed = 0;  // picks this frame's noise; same seed, same bytes
  TableEdge table;
  Disc disc;
  Tweezers tweezers;
};

}  // namespace tweezers::sim_render
