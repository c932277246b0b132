// The renderer's refusals: a bad sensor or scene is refused before anything is drawn,
// naming the first field that is wrong (check_sensor, check_scene, scene_check.hpp).
#include "sim/render/scene_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/render/renderer.hpp"
#include "tests/sim_render/test_scenes.hpp"

namespace tweezers::sim_render {
namespace {

using test_scenes::full_frame;
using test_scenes::small_sensor;
using test_scenes::typical_tweezers;

void expect_refused(const std::string& what, const std::function<void()>& f) {
  try {
    f();
    ADD_FAILURE() << "accepted, expected an error naming " << what;
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Renderer, RefusesBadParametersWithTheFieldName) {
  SensorConfig big;
  big.width = 2048;
  expect_refused("sensor.width", [&] { Renderer r(big); });
  SensorConfig tall;
  tall.height = 1025;
  expect_refused("sensor.height", [&] { Renderer r(tall); });
  SensorConfig noisy;
  noisy.noise_sigma = -1.0;
  expect_refused("sensor.noise_sigma", [&] { Renderer r(noisy); });

  const SensorConfig sensor = small_sensor();
  Renderer renderer(sensor);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(sensor.width * sensor.height));
  const auto refuses = [&](const std::string& what, auto edit) {
    Scene sc = full_frame(sensor);
    edit(sc);
    expect_refused(what, [&] { renderer.render(sc, out); });
    EXPECT_EQ(check_scene(sc, sensor).find(what), 0U) << check_scene(sc, sensor);
  };
  refuses("scene.disc.radius", [](Scene& s) { s.disc = {true, 10, 10, -2.0}; });
  refuses("scene.disc.u", [](Scene& s) { s.disc = {true, std::nan(""), 10, 5.0}; });
  refuses("scene.roi", [](Scene& s) { s.roi = {300, 0, 64, 64}; });
  refuses("scene.roi", [](Scene& s) { s.roi = {-1, 0, 64, 64}; });
  refuses("scene.roi", [](Scene& s) { s.roi = {0, 0, 0, 64}; });
  refuses("scene.exposure_s", [](Scene& s) { s.exposure_s = -0.001; });
  refuses("scene.tweezers.point_length", [](Scene& s) {
    s.tweezers = typical_tweezers();
    s.tweezers.point_length = 0.0;
  });
  refuses("scene.tweezers.tip_half_width", [](Scene& s) {
    s.tweezers = typical_tweezers();
    // A long, narrow point on a strongly tapering body: the shoulders stick out.
    s.tweezers.point_length = 100.0;
  });
  refuses("scene.tweezers", [](Scene& s) {
    s.tweezers = typical_tweezers();
    s.tweezers.grip_u = s.tweezers.tip_u;
    s.tweezers.grip_v = s.tweezers.tip_v;
  });
  refuses("scene.table.u1", [](Scene& s) { s.table = {true, 5.0, 0.0, 5.0, 100.0}; });

  Scene sc = full_frame(sensor);
  std::vector<std::uint8_t> small(10);
  expect_refused("output buffer", [&] { renderer.render(sc, small); });
}

TEST(SceneCheck, EveryEnabledPartIsCheckedWhateverPassedBeforeIt) {
  const SensorConfig sensor = small_sensor();
  Scene sc = full_frame(sensor);
  sc.table = {true, 0.0, 200.0, 320.0, 210.0};
  EXPECT_EQ(check_scene(sc, sensor), "") << "a good table";
  sc.disc = {true, 10, 10, -2.0};
  EXPECT_EQ(check_scene(sc, sensor).find("scene.disc.radius"), 0U) << check_scene(sc, sensor);
  sc.disc.radius = 5.0;
  sc.tweezers = typical_tweezers();
  sc.tweezers.grey = 300.0;
  EXPECT_EQ(check_scene(sc, sensor).find("scene.tweezers.grey"), 0U) << check_scene(sc, sensor);
  sc.tweezers.grey = 25.0;
  EXPECT_EQ(check_scene(sc, sensor), "");
}

}  // namespace
}  // namespace tweezers::sim_render
