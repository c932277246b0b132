#pragma once
// Frames for the tracker's tests, drawn by the simulator's renderer (exact-area
// anti-aliasing, seeded noise), so the truth is known to the sub-pixel.
#include <cstdint>
#include <vector>

#include "services/tracker/image.hpp"
#include "sim/render/renderer.hpp"

namespace tweezers::tracker::testing {

struct TestFrame {
  std::vector<std::uint8_t> pixels;
  sim_render::Scene scene;

  ImageView view() const {
    return ImageView{pixels.data(),   scene.roi.width, scene.roi.height,
                     scene.roi.width, scene.roi.x,     scene.roi.y};
  }
};

inline sim_render::SensorConfig sensor(double noise_sigma, std::uint64_t seed = 7, int width = 1280,
                                       int height = 1024) {
  sim_render::SensorConfig s;
  s.width = width;
  s.height = height;
  s.noise_sigma = noise_sigma;
  s.noise_seed = seed;
  return s;
}

// A scene like the simulator's: target disc somewhere right of the tweezers, the
// tweezers entering from the left, tilted down toward the table.
inline sim_render::Scene scene(double tu, double tv, double radius, double tip_u, double tip_v,
                               std::uint64_t frame_seed, int width = 1280, int height = 1024) {
  sim_render::Scene s;
  s.roi = sim_render::Roi{0, 0, width, height};
  s.frame_seed = frame_seed;
  s.disc.enabled = radius > 0.0;
  s.disc.u = tu;
  s.disc.v = tv;
  s.disc.radius = radius;
  s.tweezers.enabled = tip_u > 0.0;
  s.tweezers.tip_u = tip_u;
  s.tweezers.tip_v = tip_v;
  s.tweezers.grip_u = tip_u - 500.0;
  s.tweezers.grip_v = tip_v - 150.0;
  return s;
}

inline TestFrame render(sim_render::Renderer& r, const sim_render::Scene& s) {
  TestFrame f;
  f.scene = s;
  f.pixels.resize(static_cast<std::size_t>(s.roi.width) * static_cast<std::size_t>(s.roi.height));
  r.render(s, f.pixels);
  return f;
}

}  // namespace tweezers::tracker::testing
