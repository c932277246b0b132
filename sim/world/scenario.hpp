#pragma once
// A scenario (config/scenarios/<name>.yaml): which of the paper's three cases, how the
// grain is launched and what is randomised per trial. Loaded once and validated into
// this immutable struct; every random quantity is a [lo, hi] range sampled from the
// trial's seed by sample_trial().
#include <cstdint>
#include <string>

#include "common/config.hpp"

namespace tweezers::sim {

enum class Case { kPlane, kUpward, kDownward };

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

struct Scenario {
  std::string name;
  std::string file;
  Case kind = Case::kPlane;
  double duration_s = 0.6;  // hard stop of a trial (the window normally decides first)
  double window_s = 0.2;    // grasp within this of the target first being visible
  double hold_s = 0.1;      // held this long counts as grasped

  double radius = 0.005;  // [m]
  double density = 1050;  // [kg/m^3]
  // Start of the grain: x and z relative to the tweezers tip's initial position, y
  // absolute (the tweezers lie in y = 0). The plane case has no z: the grain is on the
  // table.
  Range start_x, start_y, start_z;
  Range vel_x, vel_y, vel_z;
  Range table_friction;
  double restitution = 0.3;

  double shore_a = 30.0;                  // fingertip silicone hardness (paper: 30 and 50)
  Range finger_friction_scale{1.0, 1.0};  // multiplies the skin's friction coefficients

  double fps = 500.0;
  double exposure_us = 200.0;
  Range noise_sigma;  // sensor noise [grey levels]
  bool motion_blur = true;
};

// Parses and validates; errors are common::ConfigError naming file, line and key.
Scenario load_scenario(const common::ConfigMap& root, const std::string& name);
Scenario load_scenario_file(const std::string& path);
// config/scenarios/<name>.yaml under dir; refuses names that are not plain words, so a
// TrialControl message cannot point the sim at an arbitrary file.
Scenario load_named_scenario(const std::string& dir, const std::string& name);

// One trial's concrete values, drawn from the scenario's ranges.
struct TrialDraw {
  double start_x = 0.0, start_y = 0.0, start_z = 0.0;
  double vel_x = 0.0, vel_y = 0.0, vel_z = 0.0;
  double table_friction = 0.0;
  double finger_friction_scale = 1.0;
  double noise_sigma = 0.0;
  std::uint64_t noise_seed = 0;
};

TrialDraw sample_trial(const Scenario& s, std::uint64_t seed) noexcept;

const char* case_name(Case c) noexcept;

}  // namespace tweezers::sim
