#pragma once
// Whether a sensor and a scene can be rendered, field by field, and the tweezers'
// outline the scene's check and the renderer share. Checking a good scene allocates
// nothing; a bad one gets the first field that is wrong and why.
#include <string>

#include "sim/render/coverage.hpp"
#include "sim/render/scene.hpp"

namespace tweezers::sim_render {

// "" when the sensor is usable, else what is wrong ("sensor.width = 2000: ...").
std::string check_sensor(const SensorConfig& sensor);
// "" when the scene can be rendered on this sensor, else the first field that cannot.
std::string check_scene(const Scene& scene, const SensorConfig& sensor);

// The tweezers' pentagon at one instant (see Tweezers in scene.hpp); false when the
// parameters give no convex outline.
bool tweezers_outline(const Tweezers& tweezers, Point tip, Point grip, ConvexPolygon& out);

}  // namespace tweezers::sim_render
