#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <cmath>
#include <vector>

#include "model/tool_params.hpp"
#include "sim/node/frame_scene.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/render/renderer.hpp"
#include "world_fixture.hpp"

namespace tweezers::sim {
namespace {

// The shipped configuration end to end: world -> scene -> pixels; the grain's intensity
// centroid (foreground minus background, in a window clear of the tweezers) must sit on
// the camera's projection of its centre.
TEST(SimFrame, RenderedDiscCentroidIsTheTrueProjection) {
  const SimConfig config = load_sim_config(testing::source_dir() + "/config/services/sim.yaml");
  const auto robot = model::RobotModel::from_urdf_file(config.robot_urdf);
  const auto camera = model::Camera::from_yaml_file(config.camera_yaml);
  const auto grip = model::grip_model_from_yaml_file(config.tweezers_yaml);
  Scenario s = load_named_scenario(config.scenario_dir, "upward");
  s.noise_sigma = {0.0, 0.0};
  s.motion_blur = false;
  World world(robot, camera, grip, config.world);
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    world.reset(s, seed);
    world.run_until(0.12 + 0.01 * static_cast<double>(seed));
    const Truth& t = world.truth();
    ASSERT_TRUE(t.target_visible);
    sim_render::Renderer renderer(make_sensor(world));
    sim_render::Scene scene = make_scene(world, seed);
    scene.tweezers.enabled = false;  // measure the grain alone
    std::vector<std::uint8_t> px(static_cast<std::size_t>(scene.roi.width * scene.roi.height));
    renderer.render(scene, px);
    const double r = scene.disc.radius + 3.0;
    double sw = 0, su = 0, sv = 0;
    for (int v = static_cast<int>(t.target_uv.y() - r); v <= static_cast<int>(t.target_uv.y() + r);
         ++v) {
      for (int u = static_cast<int>(t.target_uv.x() - r);
           u <= static_cast<int>(t.target_uv.x() + r); ++u) {
        const double w = px[static_cast<std::size_t>(v * scene.roi.width + u)] -
                         make_sensor(world).background_grey;
        sw += w;
        su += w * u;
        sv += w * v;
      }
    }
    EXPECT_NEAR(su / sw, t.target_uv.x(), 0.05) << "seed " << seed;
    EXPECT_NEAR(sv / sw, t.target_uv.y(), 0.05) << "seed " << seed;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

TEST(SimConfig, BadWorldKeyIsRefusedWithFileAndKey) {
  // A copy of the shipped file with one typo'd key must be refused, naming it.
  const std::string dir = ::testing::TempDir();
  const std::string src = testing::source_dir() + "/config/services/sim.yaml";
  std::FILE* in = std::fopen(src.c_str(), "r");
  ASSERT_NE(in, nullptr);
  std::string text;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, in)) > 0) text.append(buf, n);
  std::fclose(in);
  const std::string abs = testing::source_dir() + "/config/";
  for (auto pos = text.find("../"); pos != std::string::npos; pos = text.find("../")) {
    text.replace(pos, 3, abs);
  }
  text.replace(text.find("flip_speed:"), 11, "flip_sped:");
  const std::string path = dir + "/sim_bad.yaml";
  std::FILE* out = std::fopen(path.c_str(), "w");
  std::fwrite(text.data(), 1, text.size(), out);
  std::fclose(out);
  try {
    load_sim_config(path);
    FAIL() << "accepted a bad key";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim_bad.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("flip_spe"), std::string::npos) << what;
  }
}

// The shipped sim.yaml with one edit, in a temporary file (paths made absolute).
std::string edited_sim_yaml(const std::string& from, const std::string& to,
                            const std::string& name) {
  std::ifstream in(testing::source_dir() + "/config/services/sim.yaml");
  std::ostringstream read;
  read << in.rdbuf();
  std::string text = read.str();
  const std::string abs = testing::source_dir() + "/config/";
  for (auto pos = text.find("../"); pos != std::string::npos; pos = text.find("../")) {
    text.replace(pos, 3, abs);
  }
  const auto at = text.find(from);
  if (at == std::string::npos) return "";
  text.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SimConfig, ACommandDeadlineLongerThanTheMaxAgeIsRefusedNamingBothKeys) {
  const std::string path = edited_sim_yaml("realtime_command_deadline_ms: 20",
                                           "realtime_command_deadline_ms: 60", "sim_timing.yaml");
  ASSERT_FALSE(path.empty());
  try {
    load_sim_config(path);
    FAIL() << "accepted a deadline longer than the max age";
  } catch (const common::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim_timing.yaml:"), std::string::npos) << what;
    EXPECT_NE(what.find("realtime_command_deadline_ms"), std::string::npos) << what;
    EXPECT_NE(what.find("realtime_command_max_age_ms"), std::string::npos) << what;
  }
  const std::string equal = edited_sim_yaml("realtime_command_deadline_ms: 20",
                                            "realtime_command_deadline_ms: 50", "sim_equal.yaml");
  EXPECT_EQ(load_sim_config(equal).realtime_command_deadline_ns, 50'000'000U);
}

}  // namespace
}  // namespace tweezers::sim
