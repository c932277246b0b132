#pragma once
// The servo's controller against the simulator's world (sim/world), in one process and
// without DDS or images: each frame the features are the world's projected truth (the
// target only while in view, as the tracker reports it) with image velocities from the
// last two frames, the joint state is the world's, and the command applies for the next
// frame, as in the sim node's lockstep. What it leaves out is the tracker (its noise and
// filter lag); the pipeline tests cover those.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "model/camera.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "services/servo/config.hpp"
#include "services/servo/controller.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_params.hpp"

namespace tweezers::servo::testing {

struct SimLoopFiles {
  std::string servo_yaml;     // config/services/servo.yaml
  std::string sim_yaml;       // config/services/sim.yaml (its world: map)
  std::string scenario_yaml;  // config/scenarios/<case>.yaml
};

struct SimTrial {
  sim::Outcome outcome = sim::Outcome::kRunning;
  Strategy strategy = Strategy::kNone;
  GraspState grasp = GraspState::kWait;
  std::string reason;
  double closed_at_s = -1.0;  // sim time the servo commanded closing
  double rel_speed = -1.0;    // |grain - tips| velocity when the servo began closing [m/s]
  double max_passive = 0.0;   // largest |passive angle| during the trial [rad]
  // When the grain first comes down to the tip's height (air cases; NaN if it never does):
  double tip_vz_at_level = std::nan("");  // the tip's vertical velocity [m/s]
  double grain_vz_at_level = std::nan("");
  // Smallest |grain - tips| velocity while the grain is within 8 mm of the tip point.
  double closest_rel_speed = std::nan("");
};

class SimLoop {
 public:
  // edit, when given, changes the servo's configuration after loading.
  explicit SimLoop(const SimLoopFiles& files, void (*edit)(ServoConfig&) = nullptr);
  SimTrial run(std::uint64_t seed, double noise_px = 0.0);
  const sim::Scenario& scenario() const { return scenario_; }
  // Per-frame lines (truth, status) to this file when set.
  std::FILE* trace = nullptr;

 private:
  ServoConfig config_;
  model::RobotModel robot_;
  model::Camera camera_;
  model::GripModel grip_;
  sim::WorldParams world_params_;
  sim::Scenario scenario_;
};

}  // namespace tweezers::servo::testing
