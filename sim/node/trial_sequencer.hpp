#pragma once
// Which trial the sim runs: a system/trial start names a scenario and a seed; the
// scenario is loaded once per name, the world reset to the seed, and the renderer kept
// for the node's life (a trial changes only its noise level). Plain data, no DDS.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "common/log.hpp"
#include "msgs/tweezers.h"
#include "sim/node/sim_config.hpp"
#include "sim/render/renderer.hpp"
#include "sim/world/scenario.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

struct Trial {
  std::uint64_t id = 0;
  std::uint64_t seed = 0;
  double fps = 500.0;             // this trial's frame rate
  std::uint64_t frame_index = 0;  // frames of the trial the world has moved past
  std::uint64_t first_seq = 0;    // the node's frame seq when it started: its frame 1 is 1
};

class TrialSequencer {
 public:
  // realtime_fps: the camera rate real time runs at, whatever a scenario says.
  TrialSequencer(const SimConfig& config, World& world, double realtime_fps, common::Logger& log)
      : config_(config), world_(world), realtime_fps_(realtime_fps), log_(log) {}

  // Starts t (its scenario loaded, the world reset to its seed) after frame frame_seq.
  // False, logged, when the scenario cannot be loaded; the previous trial's data stay.
  bool start(const msgs::TrialControl& t, std::uint64_t frame_seq);

  // A trial ends when the judge decides, or at the scenario's hard stop.
  bool over() const noexcept;
  // The sim time of the trial's frame index.
  double frame_time(std::uint64_t index) const noexcept {
    return static_cast<double>(index) / trial_.fps;
  }
  // Logs what the end of the trial says: undecided at the hard stop; lockstep misses.
  void log_end(std::uint64_t lockstep_misses) const;

  const Trial& trial() const noexcept { return trial_; }
  Trial& trial() noexcept { return trial_; }
  const Scenario& scenario() const noexcept { return *scenario_; }
  // Null until the first trial started.
  sim_render::Renderer* renderer() noexcept { return renderer_.get(); }

 private:
  void keep_renderer();

  const SimConfig& config_;
  World& world_;
  double realtime_fps_;
  common::Logger& log_;
  std::map<std::string, Scenario> scenarios_;
  const Scenario* scenario_ = nullptr;
  std::unique_ptr<sim_render::Renderer> renderer_;
  Trial trial_;
  bool warned_fps_ = false;
};

}  // namespace tweezers::sim
