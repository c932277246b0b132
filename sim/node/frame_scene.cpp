#include "sim/node/frame_scene.hpp"

#include "sim/render/from_camera.hpp"
#include "sim/render/noise_table.hpp"

namespace tweezers::sim {

sim_render::SensorConfig make_sensor(const World& world) {
  sim_render::SensorConfig s;
  s.width = world.camera().intrinsics().width;
  s.height = world.camera().intrinsics().height;
  s.noise_sigma = world.draw().noise_sigma;
  s.noise_seed = kNoiseTableSeed;
  return s;
}

bool same_sensor_but_noise(const sim_render::SensorConfig& a, const sim_render::SensorConfig& b) {
  sim_render::SensorConfig a_at_b_noise = a;
  a_at_b_noise.noise_sigma = b.noise_sigma;
  return a_at_b_noise == b;
}

sim_render::Scene make_scene(const World& world, std::uint64_t frame_seq) {
  // The trial's noise draw and the frame number through one splitmix64 round.
  std::uint64_t mix = world.draw().noise_seed ^ (frame_seq * 0x9E3779B97F4A7C15ULL);
  const std::uint64_t frame_seed = sim_render::splitmix64(mix);
  const Truth& t = world.truth();
  const model::Camera& camera = world.camera();
  sim_render::Scene scene;
  scene.roi = {0, 0, camera.intrinsics().width, camera.intrinsics().height};
  scene.frame_seed = frame_seed;
  scene.exposure_s = world.scenario().motion_blur ? world.scenario().exposure_us * 1e-6 : 0.0;

  sim_render::GrainInWorld grain{t.target_pos, t.target_vel, world.scenario().radius};
  scene.disc.enabled = sim_render::project_grain(camera, grain, scene.disc);

  sim_render::TweezersInWorld tw;
  tw.tip = t.tip_pos;
  tw.tip_velocity = t.tip_vel;
  // The grip end of the silhouette: the tweezers frame origin, brought onto the tweezers'
  // centre plane through the tip (the frame sits on the thumb's contact, off that plane).
  const Eigen::Vector3d axis = world.tool_pose().linear().col(0);
  tw.grip = t.tip_pos - axis * axis.dot(t.tip_pos - t.grip_pos);
  tw.grip_velocity = t.grip_vel;
  scene.tweezers.enabled = sim_render::project_tweezers(camera, tw, scene.tweezers);

  if (world.scenario().kind == Case::kPlane) {
    // The table's front edge at the tweezers' plane, seen edge-on.
    scene.table.enabled =
        sim_render::project_table_edge(camera, Eigen::Vector3d(t.tip_pos.x() - 1.0, 0.0, 0.0),
                                       Eigen::Vector3d(t.tip_pos.x() + 1.0, 0.0, 0.0), scene.table);
  }
  return scene;
}

}  // namespace tweezers::sim
