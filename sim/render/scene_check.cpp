#include "sim/render/scene_check.hpp"

#include <cmath>
#include <sstream>
#include <string_view>

namespace tweezers::sim_render {
namespace {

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

std::string check_table(const TableEdge& t) {
  std::string e;
  if (!(e = check_coordinate("scene.table.u0", t.u0)).empty()) return e;
  if (!(e = check_coordinate("scene.table.v0", t.v0)).empty()) return e;
  if (!(e = check_coordinate("scene.table.u1", t.u1)).empty()) return e;
  if (!(e = check_coordinate("scene.table.v1", t.v1)).empty()) return e;

  if (!(std::abs(t.u1 - t.u0) > 1e-6)) {
    return describe("scene.table.u1", t.u1,
                    "must differ from u0 (the edge is a "
                    "line across the image, not vertical)");
  }
  return {};
}

std::string check_disc(const Disc& d) {
  std::string e;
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
  return {};
}

std::string check_tweezers(const Tweezers& t) {
  std::string e;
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
    return describe(
        "scene.tweezers", length,
        "tip-to-grip length must exceed point_length (" + std::to_string(t.point_length) + " px)");
  }
  ConvexPolygon poly;
  if (!tweezers_outline(t, {t.tip_u, t.tip_v}, {t.grip_u, t.grip_v}, poly)) {
    return describe("scene.tweezers.tip_half_width", t.tip_half_width,
                    "the outline is not convex: the point flares out (make point_length "
                    "shorter or tip_half_width closer to grip_half_width)");
  }
  return {};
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
  if (sc.table.enabled && !(e = check_table(sc.table)).empty()) return e;
  if (sc.disc.enabled && !(e = check_disc(sc.disc)).empty()) return e;
  if (sc.tweezers.enabled) return check_tweezers(sc.tweezers);
  return {};
}

}  // namespace tweezers::sim_render
