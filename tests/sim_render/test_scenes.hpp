#pragma once
// Sensors and scenes the renderer's tests share.
#include "sim/render/scene.hpp"

namespace tweezers::sim_render::test_scenes {

inline SensorConfig small_sensor(double sigma = 0.0) {
  SensorConfig s;
  s.width = 320;
  s.height = 256;
  s.noise_sigma = sigma;
  return s;
}

inline Scene full_frame(const SensorConfig& s) {
  Scene sc;
  sc.roi = {0, 0, s.width, s.height};
  return sc;
}

// Tweezers from the upper left with their tip near the frame's middle.
inline Tweezers typical_tweezers() {
  Tweezers t;
  t.enabled = true;
  t.tip_u = 150.3;
  t.tip_v = 120.7;
  t.grip_u = 20.0;
  t.grip_v = 30.0;
  t.grip_half_width = 10.0;
  t.tip_half_width = 3.0;
  t.point_length = 6.0;
  t.grey = 25.0;
  return t;
}

}  // namespace tweezers::sim_render::test_scenes
