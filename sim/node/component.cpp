// The simulator's command line, as a component (sim/node/component.hpp): the sim node,
// and `render`, which draws one frame of a scenario offline and prints where the target
// centre and tweezers_tip truly are.
#include "sim/node/component.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "common/cli.hpp"
#include "common/json.hpp"
#include "common/run_main.hpp"
#include "model/tool_params.hpp"
#include "runtime/options.hpp"
#include "runtime/shutdown.hpp"
#include "sim/node/frame_scene.hpp"
#include "sim/node/sim_config.hpp"
#include "sim/node/sim_node.hpp"
#include "sim/render/image_io.hpp"
#include "sim/render/renderer.hpp"

namespace {

using namespace tweezers;

int render(const common::Cli& cli) {
  const sim::SimConfig config = sim::load_sim_config(cli.get("config"));
  const auto robot = model::RobotModel::from_urdf_file(config.robot_urdf);
  const auto camera = model::Camera::from_yaml_file(config.camera_yaml);
  const auto grip = model::grip_model_from_yaml_file(config.tweezers_yaml);
  const sim::Scenario scenario = sim::load_named_scenario(config.scenario_dir, cli.get("scenario"));
  const long long seed = cli.get_int("seed");
  if (seed < 0) throw common::CliError("--seed: must be >= 0");
  const double t = cli.get_double("time");
  if (t < 0.0 || t > scenario.duration_s) {
    throw common::CliError("--time: must lie in [0, " + std::to_string(scenario.duration_s) +
                           "] s (the scenario's duration)");
  }
  sim::World world(robot, camera, grip, config.world);
  world.reset(scenario, static_cast<std::uint64_t>(seed));
  // No servo offline: the hand holds its home pose while the grain moves.
  world.run_until(t);
  const sim::Truth& truth = world.truth();
  const auto frame_seq = static_cast<std::uint64_t>(truth.t * scenario.fps);

  sim_render::Renderer renderer(sim::make_sensor(world));
  const sim_render::Scene scene = sim::make_scene(world, frame_seq);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(scene.roi.width) *
                                   static_cast<std::size_t>(scene.roi.height));
  renderer.render(scene, pixels);
  sim_render::write_png(cli.get("out"), pixels, scene.roi.width, scene.roi.height);

  if (cli.has("json")) {
    common::JsonWriter j;
    j.begin_object();
    j.key("scenario").value(scenario.name);
    j.key("seed").value(seed);
    j.key("time").value(truth.t);
    j.key("out").value(cli.get("out"));
    j.key("width").value(scene.roi.width);
    j.key("height").value(scene.roi.height);
    j.key("target").begin_object();
    j.key("u").value(truth.target_uv.x());
    j.key("v").value(truth.target_uv.y());
    j.key("radius_px").value(scene.disc.radius);
    j.key("visible").value(truth.target_visible);
    j.key("position")
        .array(
            std::vector<double>{truth.target_pos.x(), truth.target_pos.y(), truth.target_pos.z()});
    j.end_object();
    j.key("tweezers_tip").begin_object();
    j.key("u").value(truth.tip_uv.x());
    j.key("v").value(truth.tip_uv.y());
    j.key("position")
        .array(std::vector<double>{truth.tip_pos.x(), truth.tip_pos.y(), truth.tip_pos.z()});
    j.end_object();
    j.key("outcome").value(std::string(sim::outcome_name(truth.outcome)));
    j.end_object();
    std::puts(j.str().c_str());
  } else {
    std::printf("%s: target (%.3f, %.3f) px%s, tweezers_tip (%.3f, %.3f) px at t = %.4f s\n",
                cli.get("out").c_str(), truth.target_uv.x(), truth.target_uv.y(),
                truth.target_visible ? "" : " (out of view)", truth.tip_uv.x(), truth.tip_uv.y(),
                truth.t);
  }
  return 0;
}

}  // namespace

namespace tweezers::sim {

int sim_component(int argc, char** argv, runtime::ShutdownSignal& shutdown) {
  common::Cli cli("tweezers-sim",
                  "The tweezers simulator: stands in for the camera, the frame grabber, the "
                  "hardware bridge and the hand. Without a subcommand it runs as the sim node "
                  "(camera/frame, hand/joint_state, sim/ground_truth out; hand/joint_command, "
                  "system/trial in); 'render' draws one frame offline.");
  runtime::add_node_options(cli, "sim", "config/services/sim.yaml");
  cli.flag("realtime", "wall-clock frame rate, commands applied when they arrive")
      .flag("lockstep", "frame k+1 waits for the command of frame k (overrides the config)")
      .epilog("Exit codes: 0 ok, 1 bad configuration or file, 2 usage error.");
  common::Cli& render_cli = cli.command("render", "draw one frame of a scenario offline");
  render_cli.option("config", "FILE", "sim configuration (YAML)", "config/services/sim.yaml")
      .option("scenario", "NAME", "config/scenarios/NAME.yaml", "plane_slide")
      .option("seed", "N", "trial seed", "1")
      .option("time", "T", "sim time of the frame [s]", "0.1")
      .option("out", "FILE", "image to write, .png or .pgm", "frame.png")
      .flag("json", "print the result as JSON")
      .epilog(
          "Example:\n  tweezers-sim render --scenario upward --seed 3 --time 0.15 --out f.png "
          "--json\nExit codes: 0 ok, 1 bad configuration or file, 2 usage error.");
  if (auto rc = cli.parse(argc, argv)) return *rc;
  return common::run_main("tweezers-sim", [&]() -> int {
    if (cli.chosen_command().empty()) {
      common::Logger log("sim");
      runtime::configure_logger(cli, log);
      sim::SimConfig config = sim::load_sim_config(cli.get("config"));
      if (cli.has("realtime") && cli.has("lockstep")) {
        throw common::CliError("--realtime and --lockstep exclude each other");
      }
      if (cli.has("realtime")) config.lockstep = false;
      if (cli.has("lockstep")) config.lockstep = true;
      return sim::run_sim_node(config, runtime::node_options(cli), log, shutdown);
    }
    return render(cli.subcommand("render"));
  });
}

}  // namespace tweezers::sim
