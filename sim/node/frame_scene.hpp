#pragma once
// The world's state as the renderer's image-space scene (through model::Camera, via
// sim_render_camera): the grain, the tweezers' silhouette from the grip to
// `tweezers_tip`, and the table's edge in the plane case.
#include <cstdint>

#include "sim/render/scene.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

sim_render::Scene make_scene(const World& world, std::uint64_t frame_seed);

// The sensor for a trial: the camera's size, the trial's noise draw.
sim_render::SensorConfig make_sensor(const World& world);

}  // namespace tweezers::sim
