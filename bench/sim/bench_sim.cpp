// World step rate and one full frame (20 substeps + render) on the shipped configuration.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "bench/provenance_main.hpp"
#include "model/tool_params.hpp"
#include "sim/node/frame_scene.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/render/renderer.hpp"

namespace {

using namespace tweezers;

struct Setup {
  sim::SimConfig config;
  model::RobotModel robot;
  model::Camera camera;
  model::GripModel grip;
  sim::Scenario scenario;
  static std::string root() {
    const char* d = std::getenv("TWEEZERS_SOURCE_DIR");
    return d ? d : ".";
  }
  Setup()
      : config(sim::load_sim_config(root() + "/config/services/sim.yaml")),
        robot(model::RobotModel::from_urdf_file(config.robot_urdf)),
        camera(model::Camera::from_yaml_file(config.camera_yaml)),
        grip(model::grip_model_from_yaml_file(config.tweezers_yaml)),
        scenario(sim::load_named_scenario(config.scenario_dir, "plane_slide")) {}
};

void BM_WorldStep(benchmark::State& state) {
  Setup s;
  sim::World world(s.robot, s.camera, s.grip, s.config.world);
  world.reset(s.scenario, 1);
  for (auto _ : state) {
    world.step();
    if (world.truth().t > 0.7) world.reset(s.scenario, 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldStep);

void BM_FrameStepAndRender(benchmark::State& state) {
  Setup s;
  sim::World world(s.robot, s.camera, s.grip, s.config.world);
  world.reset(s.scenario, 1);
  sim_render::Renderer renderer(sim::make_sensor(world));
  std::vector<std::uint8_t> px(1280 * 1024);
  const int substeps = static_cast<int>(1.0 / (s.scenario.fps * s.config.world.substep_s) + 0.5);
  std::uint64_t seq = 0;
  for (auto _ : state) {
    for (int k = 0; k < substeps; ++k) world.step();
    renderer.render(sim::make_scene(world, ++seq), px);
    benchmark::DoNotOptimize(px.data());
    if (world.truth().t > 0.7) world.reset(s.scenario, 1);
  }
}
BENCHMARK(BM_FrameStepAndRender)->Unit(benchmark::kMicrosecond);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
