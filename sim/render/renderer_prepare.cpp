// The renderer's per-frame set-up, before any row is drawn: how many blur samples each
// primitive needs at its speed, where it is at each, its rows' bounds, and the table
// edge. Allocates nothing (the sample arrays are fixed).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/render/renderer.hpp"

namespace tweezers::sim_render {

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

}  // namespace tweezers::sim_render
