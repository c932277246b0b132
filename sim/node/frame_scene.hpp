#pragma once
// The world's state as the renderer's image-space scene (through model::Camera, via
// sim_render_camera): the grain, the tweezers' silhouette from the grip to
// `tweezers_tip`, and the table's edge in the plane case.
#include <cstdint>

#include "sim/render/scene.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

// frame_seq numbers the frame within its trial (the node's count since the trial
// started), so a seed's images do not depend on what ran before; the trial's noise draw
// is mixed into it, so each trial's frames pick their own rows of the noise table.
sim_render::Scene make_scene(const World& world, std::uint64_t frame_seq);

// The sensor: the camera's size and the trial's noise level. Its noise table has one
// fixed seed, so one renderer serves every trial (Renderer::set_noise_sigma); the trial's
// noise draw picks the table's rows through make_scene's frame seed.
sim_render::SensorConfig make_sensor(const World& world);
inline constexpr std::uint64_t kNoiseTableSeed = 0x7477656578657273ULL;

// Equal but for the noise level: a renderer for one serves the other after
// set_noise_sigma.
bool same_sensor_but_noise(const sim_render::SensorConfig& a, const sim_render::SensorConfig& b);

}  // namespace tweezers::sim
