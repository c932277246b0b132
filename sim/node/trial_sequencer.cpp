#include "sim/node/trial_sequencer.hpp"

#include <exception>

#include "sim/node/frame_scene.hpp"

namespace tweezers::sim {

bool TrialSequencer::start(const msgs::TrialControl& t, std::uint64_t frame_seq) {
  const std::string name = t.scenario().to_string();
  try {
    auto it = scenarios_.find(name);
    if (it == scenarios_.end()) {
      it = scenarios_.emplace(name, load_named_scenario(config_.scenario_dir, name)).first;
    }
    scenario_ = &it->second;
    world_.reset(*scenario_, t.seed());
    keep_renderer();
  } catch (const std::exception& e) {
    log_.error("trial %llu: cannot start scenario '%s': %s",
               static_cast<unsigned long long>(t.trial_id()), name.c_str(), e.what());
    return false;
  }
  trial_.fps = config_.lockstep ? scenario_->fps : realtime_fps_;
  if (!config_.lockstep && trial_.fps != scenario_->fps && !warned_fps_) {
    warned_fps_ = true;
    log_.info("real time at the camera rate %.0f fps (scenario '%s' says %.0f)", trial_.fps,
              name.c_str(), scenario_->fps);
  }
  trial_.id = t.trial_id();
  trial_.seed = t.seed();
  trial_.frame_index = 0;
  trial_.first_seq = frame_seq;
  return true;
}

// One renderer for the node's life: a trial changes only the noise level (its noise draw
// goes into each frame's seed, make_scene). Building one is 2-4 ms of Gaussian draws,
// which on the real-time loop stalled the camera at every trial's start; only the first
// trial, before any frame flows, pays it.
void TrialSequencer::keep_renderer() {
  const sim_render::SensorConfig sensor = make_sensor(world_);
  if (renderer_ && same_sensor_but_noise(renderer_->sensor(), sensor)) {
    renderer_->set_noise_sigma(sensor.noise_sigma);
  } else {
    renderer_ = std::make_unique<sim_render::Renderer>(sensor);
  }
}

bool TrialSequencer::over() const noexcept {
  if (world_.truth().outcome != Outcome::kRunning) return true;
  return world_.truth().t >= scenario_->duration_s;
}

void TrialSequencer::log_end(std::uint64_t lockstep_misses) const {
  if (world_.truth().outcome == Outcome::kRunning) {
    // The hard stop came first: the grain was never grasped in time.
    log_.warn("trial %llu: undecided at the %.2f s hard stop; reporting timeout",
              static_cast<unsigned long long>(trial_.id), scenario_->duration_s);
  }
  if (config_.lockstep && lockstep_misses > 0) {
    // Each one held the previous command for a frame: the trial no longer repeats.
    log_.warn("trial %llu: %llu of %llu frames had no command within the lockstep timeout",
              static_cast<unsigned long long>(trial_.id),
              static_cast<unsigned long long>(lockstep_misses),
              static_cast<unsigned long long>(trial_.frame_index));
  }
}

}  // namespace tweezers::sim
