#pragma once
// The world's state as the renderer's image-space scene (through model::Camera, via
// sim_render_camera): the grain, the tweezers' silhouette from the grip to
// `tweezers_tip`, and the table's edge in the plane case.
#include <cstdint>

#include "sim/render/scene.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

// frame_seq numbers the frame; the trial's noise draw is mixed into it, so each trial's
// frames pick their own rows of the sensor's noise table.
sim_render::Scene make_scene(const World& world, std::uint64_t frame_seq);

// The sensor: the camera's size and the noise level. Its noise table has one fixed seed,
// so one renderer serves every trial with the same sensor: a table is 64k Gaussian draws
// (2-4 ms here), which a table per trial cost every trial start, and at 1000 fps, where
// the pipeline fills both cores, a build off the loop thread waited a third of a second.
sim_render::SensorConfig make_sensor(const World& world);
inline constexpr std::uint64_t kNoiseTableSeed = 0x7477656578657273ULL;

// Equal sensors render alike: one renderer can stand in for the other.
bool same_sensor(const sim_render::SensorConfig& a, const sim_render::SensorConfig& b);

}  // namespace tweezers::sim
