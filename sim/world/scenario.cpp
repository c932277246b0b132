#include "sim/world/scenario.hpp"

#include <filesystem>

#include "sim/world/rng.hpp"

namespace tweezers::sim {

namespace {

Range range(const common::ConfigMap& m, const std::string& key, common::Bounds bounds) {
  const auto v = m.numbers(key, 2, bounds);
  if (v[0] > v[1]) m.fail(key, "range [lo, hi] has lo > hi");
  return {v[0], v[1]};
}

}  // namespace

const char* case_name(Case c) noexcept {
  switch (c) {
    case Case::kPlane:
      return "plane";
    case Case::kUpward:
      return "upward";
    case Case::kDownward:
      return "downward";
  }
  return "unknown";
}

Scenario load_scenario(const common::ConfigMap& root, const std::string& name) {
  Scenario s;
  s.name = name;
  s.file = root.file();
  const std::string kind = root.choice("case", {"plane", "upward", "downward"});
  s.kind = kind == "plane" ? Case::kPlane : kind == "upward" ? Case::kUpward : Case::kDownward;
  s.duration_s = root.number("duration_s", {.min = 0.01, .max = 10.0});
  s.window_s = root.number("window_s", {.min = 0.0, .max = 10.0, .min_exclusive = true});
  s.hold_s = root.number("hold_s", {.min = 0.0, .max = 1.0});
  if (s.duration_s < s.window_s) root.fail("duration_s", "shorter than window_s");

  const auto t = root.map("target");
  s.radius = t.number("radius", {.min = 0.0005, .max = 0.05});
  s.density = t.number("density", {.min = 10.0, .max = 20000.0});
  const common::Bounds pos{.min = -0.5, .max = 0.5};
  const common::Bounds vel{.min = -10.0, .max = 10.0};
  s.start_x = range(t, "start_x", pos);
  s.start_y = range(t, "start_y", {.min = -0.05, .max = 0.05});
  if (s.kind == Case::kPlane) {
    // On the table: the height is the radius, not a choice.
    if (t.has("start_z")) t.fail("start_z", "the plane case starts on the table; remove it");
  } else {
    s.start_z = range(t, "start_z", pos);
  }
  s.vel_x = range(t, "velocity_x", vel);
  s.vel_y = range(t, "velocity_y", vel);
  s.vel_z = range(t, "velocity_z", vel);
  if (s.kind == Case::kPlane && (s.vel_z.lo != 0.0 || s.vel_z.hi != 0.0)) {
    t.fail("velocity_z", "the plane case slides on the table: use [0, 0]");
  }
  s.table_friction = range(t, "table_friction", {.min = 0.0, .max = 2.0});
  s.restitution = t.number("restitution", {.min = 0.0, .max = 1.0});

  const auto f = root.map("fingers");
  s.shore_a = f.number("shore_a", {.min = 10.0, .max = 90.0});
  s.finger_friction_scale = range(f, "friction_scale", {.min = 0.1, .max = 10.0});

  const auto c = root.map("camera");
  s.fps = c.number("fps", {.min = 1.0, .max = 10000.0});
  s.exposure_us = c.number("exposure_us", {.min = 0.0, .max = 1e6});
  if (s.exposure_us > 1e6 / s.fps) c.fail("exposure_us", "longer than the frame period");
  s.noise_sigma = range(c, "noise_sigma", {.min = 0.0, .max = 50.0});
  s.motion_blur = c.boolean("motion_blur");
  root.finish();
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  const auto root = common::ConfigMap::load_file(path);
  return load_scenario(root, std::filesystem::path(path).stem().string());
}

Scenario load_named_scenario(const std::string& dir, const std::string& name) {
  bool plain = !name.empty();
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    plain = plain && ok;
  }
  if (!plain) {
    throw common::ConfigError("scenario name '" + name +
                              "': only letters, digits, '_' and '-' are allowed");
  }
  const std::string path = (std::filesystem::path(dir) / (name + ".yaml")).string();
  if (!std::filesystem::is_regular_file(path)) {
    throw common::ConfigError("scenario '" + name + "': no file " + path);
  }
  return load_scenario(common::ConfigMap::load_file(path), name);
}

TrialDraw sample_trial(const Scenario& s, std::uint64_t seed) noexcept {
  // The draw order is part of the trial's definition: append, never reorder.
  SimRng rng(seed);
  TrialDraw d;
  d.start_x = rng.uniform(s.start_x.lo, s.start_x.hi);
  d.start_y = rng.uniform(s.start_y.lo, s.start_y.hi);
  d.start_z = rng.uniform(s.start_z.lo, s.start_z.hi);
  d.vel_x = rng.uniform(s.vel_x.lo, s.vel_x.hi);
  d.vel_y = rng.uniform(s.vel_y.lo, s.vel_y.hi);
  d.vel_z = rng.uniform(s.vel_z.lo, s.vel_z.hi);
  d.table_friction = rng.uniform(s.table_friction.lo, s.table_friction.hi);
  d.finger_friction_scale = rng.uniform(s.finger_friction_scale.lo, s.finger_friction_scale.hi);
  d.noise_sigma = rng.uniform(s.noise_sigma.lo, s.noise_sigma.hi);
  d.noise_seed = rng.next_u64();
  return d;
}

}  // namespace tweezers::sim
