#include "sim/node/sim_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "common/clock.hpp"
#include "model/tool_params.hpp"
#include "msgs/tweezersPubSubTypes.h"
#include "runtime/trace_history.hpp"
#include "sim/node/frame_scene.hpp"
#include "sim/render/renderer.hpp"
#include "sim/world/lockstep.hpp"
#include "sim/world/world.hpp"

namespace tweezers::sim {

namespace {

using common::monotonic_ns;
namespace rt = runtime;

msgs::TrialOutcome to_msg(Outcome o) {
  switch (o) {
    case Outcome::kRunning:
      return msgs::OUTCOME_RUNNING;
    case Outcome::kGrasped:
      return msgs::OUTCOME_GRASPED;
    case Outcome::kFlipped:
      return msgs::OUTCOME_FLIPPED;
    case Outcome::kMissed:
      return msgs::OUTCOME_MISSED;
    case Outcome::kDropped:
      return msgs::OUTCOME_DROPPED;
    case Outcome::kTimeout:
      return msgs::OUTCOME_TIMEOUT;
    case Outcome::kLost:
      return msgs::OUTCOME_LOST;
  }
  return msgs::OUTCOME_RUNNING;
}

msgs::ContactState to_msg(model::ContactState c) {
  switch (c) {
    case model::ContactState::kSoftFinger:
      return msgs::CONTACT_SOFT_FINGER;
    case model::ContactState::kPoint:
      return msgs::CONTACT_POINT;
    case model::ContactState::kSliding:
      return msgs::CONTACT_SLIDING;
  }
  return msgs::CONTACT_SLIDING;
}

msgs::Vec3 vec(const Eigen::Vector3d& v) {
  msgs::Vec3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

class SimNode {
  static constexpr int kFirstFrameRepeats = 3;
  static constexpr double kStateRateHz = 1000.0;  // the bridge's rate (hw/PROTOCOL.md)
  static constexpr std::chrono::nanoseconds kIdleLook = std::chrono::milliseconds(50);

 public:
  SimNode(const SimConfig& config, const rt::NodeOptions& options, common::Logger& log,
          rt::ShutdownSignal& shutdown)
      : config_(config),
        log_(log),
        shutdown_(shutdown),
        robot_(model::RobotModel::from_urdf_file(config.robot_urdf)),
        camera_(model::Camera::from_yaml_file(config.camera_yaml)),
        grip_(model::grip_model_from_yaml_file(config.tweezers_yaml)),
        world_(robot_, camera_, grip_, config.world),
        gate_(config.lockstep_timeout_ns),
        node_(options, log),
        frames_(node_.make_writer<msgs::FramePubSubType>(rt::topics::kFrame, rt::Role::kFrames)),
        states_(node_.make_writer<msgs::JointStatePubSubType>(rt::topics::kJointState,
                                                              rt::Role::kState)),
        truth_(node_.make_writer<msgs::GroundTruthPubSubType>(
            rt::topics::kGroundTruth, rt::Role::kStatus, {.depth = rt::kTrialHistoryDepth})),
        commands_(node_.make_reader<msgs::JointCommandPubSubType>(rt::topics::kJointCommand,
                                                                  rt::Role::kCommand)),
        trials_(
            node_.make_reader<msgs::TrialControlPubSubType>(rt::topics::kTrial, rt::Role::kEvents)),
        status_(node_.make_reader<msgs::ServoStatusPubSubType>(rt::topics::kServoStatus,
                                                               rt::Role::kStatus)),
        rejected_(node_.counter("sim.commands_rejected")),
        lockstep_misses_(node_.counter("sim.lockstep_misses")),
        stale_(node_.counter("sim.commands_stale")),
        deadline_holds_(node_.counter("sim.deadline_holds")),
        loan_failures_(node_.counter("sim.frame_loan_failures")),
        frames_published_(node_.counter("sim.frames_published")),
        ticks_skipped_(node_.counter("sim.realtime_ticks_skipped")),
        trials_run_(node_.counter("sim.trials")),
        // Real time runs at the deployment's camera rate, the one every node's deadlines
        // come from (the paper's 500 fps when none is given).
        realtime_fps_(options.deadlines.camera_rate_hz > 0.0 ? options.deadlines.camera_rate_hz
                                                             : 500.0) {
    const int n = robot_.num_actuated();
    if (n > static_cast<int>(msgs::MAX_JOINTS)) {
      throw std::runtime_error("the robot has " + std::to_string(n) +
                               " actuated joints; messages carry at most 16");
    }
    hand_.qdot_d = Eigen::VectorXd::Zero(n);
    hand_.q_d = Eigen::VectorXd::Zero(n);
    node_.start_diagnostics();
    log_.info("ready: %s mode, %d actuated joints, scenarios in %s",
              config_.lockstep ? "lockstep" : "realtime", n, config_.scenario_dir.c_str());
  }

  int run() {
    // Commands are applied in the thread that delivers them (Reader::on_data): in
    // lockstep the next frame is rendered and sent right there, a context switch less
    // per frame than waking this thread; in real time the command takes effect at its
    // arrival. This thread hears system/trial, keeps the lockstep timeout and, in real
    // time, the camera's clock.
    const auto answering = commands_.on_data([this] { on_commands(); });
    if (!config_.lockstep) {
      realtime_run();
    } else {
      // Wakes for a trial message, else when the frame waited for would time out (at
      // most every 50 ms, for shutdown): the frames' own pace is the command callback's.
      std::chrono::nanoseconds next_look = kIdleLook;
      while (!shutdown_.requested()) {
        trials_.wait(next_look);
        std::unique_lock lock(state_mutex_);
        handle_trial_messages();
        begin_lockstep_trial(lock);
        if (running_ && publish_first_frame_) {
          publish_first_frame_ = false;
          first_frame_repeats_ = 0;
          lockstep_publish();
        } else if (running_) {
          check_lockstep_timeout();
        }
        next_look = running_ ? std::clamp<std::chrono::nanoseconds>(
                                   std::chrono::nanoseconds(gate_.remaining_ns(monotonic_ns())),
                                   std::chrono::milliseconds(1), kIdleLook)
                             : kIdleLook;
      }
    }
    return 0;
  }

 private:
  void handle_trial_messages() {
    msgs::TrialControl t;
    while (trials_.take(t)) {
      if (t.command() == msgs::TRIAL_STOP) {
        if (running_) log_.info("trial %llu stopped", static_cast<unsigned long long>(trial_id_));
        running_ = false;
        starting_ = false;
        pending_start_ = false;
        continue;
      }
      start_trial(t);
    }
  }

  void start_trial(const msgs::TrialControl& t) {
    const std::string name = t.scenario().to_string();
    try {
      auto it = scenarios_.find(name);
      if (it == scenarios_.end()) {
        it = scenarios_.emplace(name, load_named_scenario(config_.scenario_dir, name)).first;
      }
      scenario_ = &it->second;
      world_.reset(*scenario_, t.seed());
      // One renderer for the node's life: a trial changes only the noise level (its noise
      // draw goes into each frame's seed, make_scene). Building one is 2-4 ms of Gaussian
      // draws, which on the real-time loop stalled the camera at every trial's start;
      // only the first trial, before any frame flows, pays it now.
      const sim_render::SensorConfig sensor = make_sensor(world_);
      if (renderer_ && same_sensor_but_noise(renderer_->sensor(), sensor)) {
        renderer_->set_noise_sigma(sensor.noise_sigma);
      } else {
        renderer_ = std::make_unique<sim_render::Renderer>(sensor);
      }
    } catch (const std::exception& e) {
      log_.error("trial %llu: cannot start scenario '%s': %s",
                 static_cast<unsigned long long>(t.trial_id()), name.c_str(), e.what());
      running_ = false;
      starting_ = false;
      pending_start_ = false;
      return;
    }
    fps_ = config_.lockstep ? scenario_->fps : realtime_fps_;
    if (!config_.lockstep && fps_ != scenario_->fps && !warned_fps_) {
      warned_fps_ = true;
      log_.info("real time at the camera rate %.0f fps (scenario '%s' says %.0f)", fps_,
                name.c_str(), scenario_->fps);
    }
    trial_id_ = t.trial_id();
    seed_ = t.seed();
    frame_index_ = 0;
    trial_first_seq_ = frame_seq_;
    servo_failed_ = false;
    gate_.reset();
    hand_.mode = CommandMode::kHold;
    hand_.qdot_d.setZero();
    hand_.grip_force = config_.world.initial_grip_force;
    hand_.close = false;
    world_.set_command(hand_);
    command_live_ = false;
    last_applied_ = msgs::Trace{};
    trials_run_.add();
    misses_at_start_ = lockstep_misses_.get();
    if (!config_.lockstep) {
      // The camera keeps streaming (idle frames) while the servo resets: see realtime_run.
      running_ = false;
      starting_ = true;
      start_deadline_ns_ = monotonic_ns() + config_.servo_ready_timeout_ns;
      return;
    }
    // The run loop waits for the servo, then starts the trial (begin_lockstep_trial).
    running_ = false;
    publish_first_frame_ = false;
    pending_start_ = true;
    log_.debug("trial %llu: %s seed %llu", static_cast<unsigned long long>(trial_id_), name.c_str(),
               static_cast<unsigned long long>(seed_));
  }

  // Lockstep: a started trial runs once the servo has reset for it. The wait (up to
  // servo_ready_timeout) runs without the state lock, so a command delivered meanwhile
  // is not held up on it (it is counted stale: no trial runs yet). Trial messages that
  // came during the wait are handled after it: a stop cancels the start, a newer start
  // waits again. Frame 0 is stamped when it is sent, after the (variable) wait, so the
  // first frames are not behind the grid (which would move it up at a load-dependent
  // frame).
  void begin_lockstep_trial(std::unique_lock<std::mutex>& lock) {
    while (pending_start_ && !shutdown_.requested()) {
      const std::uint64_t waited_for = trial_id_;
      lock.unlock();
      wait_for_servo();
      lock.lock();
      handle_trial_messages();
      if (pending_start_ && trial_id_ == waited_for) {
        pending_start_ = false;
        running_ = true;
        publish_first_frame_ = true;
      }
    }
  }

  // The servo resets on system/trial and says so on servo/status; frames before that
  // would be judged by the previous trial's state machine.
  // Also waits for the frame and command links: a frame nobody reads, or a command sent
  // before its reader matched, would cost the first trial a lockstep miss.
  void wait_for_servo() {
    const std::uint64_t end = monotonic_ns() + config_.servo_ready_timeout_ns;
    msgs::ServoStatus s;
    while (monotonic_ns() < end && !shutdown_.requested() &&
           (frames_.matched() < 1 || commands_.matched() < 1)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    while (monotonic_ns() < end && !shutdown_.requested()) {
      status_.wait(std::chrono::milliseconds(5));
      while (status_.take(s)) {
        if (s.trial_id() == trial_id_) return;
      }
    }
    log_.warn("trial %llu: no servo/status for it within %.0f ms; starting anyway",
              static_cast<unsigned long long>(trial_id_),
              static_cast<double>(config_.servo_ready_timeout_ns) / 1e6);
  }

  // Real time, between a trial's start and its first frame: true once the servo has said
  // it reset for this trial (or the wait timed out, which is logged).
  bool servo_ready_now() {
    msgs::ServoStatus s;
    while (status_.take(s)) {
      if (s.trial_id() == trial_id_) return true;
    }
    if (monotonic_ns() < start_deadline_ns_) return false;
    log_.warn("trial %llu: no servo/status for it within %.0f ms; starting anyway",
              static_cast<unsigned long long>(trial_id_),
              static_cast<double>(config_.servo_ready_timeout_ns) / 1e6);
    return true;
  }

  void watch_servo_status() {
    msgs::ServoStatus s;
    while (status_.take(s)) {
      if (s.trial_id() == trial_id_ && s.grasp() == msgs::GRASP_FAILED && !servo_failed_) {
        servo_failed_ = true;
        world_.servo_gave_up();
      }
    }
  }

  // Converts and applies a command, which took effect at applied_ns (its trace says so);
  // false (counted) when it does not fit this robot.
  bool apply(const msgs::JointCommand& c, std::uint64_t applied_ns) {
    const int n = robot_.num_actuated();
    if (c.model_hash() != robot_.model_hash() || c.count() != n) {
      rejected_.add();
      return false;
    }
    for (int i = 0; i < n; ++i) {
      const double qd = c.qdot_d()[static_cast<std::size_t>(i)];
      const double pd = c.q_d()[static_cast<std::size_t>(i)];
      if (!std::isfinite(qd) || !std::isfinite(pd)) {
        rejected_.add();
        return false;
      }
      hand_.qdot_d[i] = qd;
      hand_.q_d[i] = pd;
    }
    if (!std::isfinite(c.grip_force()) || c.grip_force() < 0.0 ||
        c.mode() > msgs::COMMAND_POSITION) {
      rejected_.add();
      return false;
    }
    hand_.mode = c.mode() == msgs::COMMAND_VELOCITY   ? CommandMode::kVelocity
                 : c.mode() == msgs::COMMAND_POSITION ? CommandMode::kPosition
                                                      : CommandMode::kHold;
    hand_.grip_force = c.grip_force();
    hand_.close = c.close();
    world_.set_command(hand_);
    last_applied_ = c.trace();
    last_applied_.applied_ns(applied_ns);
    return true;
  }

  // A command answering a frame older than the one last applied, or written too long
  // ago, would move the hand toward where the grain was: under packet loss a reliable
  // repair can arrive late, and a restarted servo may answer old frames.
  bool stale_in_realtime(const msgs::JointCommand& c, std::uint64_t now_ns) const {
    if (c.trace().frame_seq() < last_applied_.frame_seq()) return true;
    return c.trace().command_pub_ns() + config_.realtime_command_max_age_ns < now_ns;
  }

  double frame_time(std::uint64_t index) const { return static_cast<double>(index) / fps_; }

  // What a camera tick sends, taken from the world under the state lock: a frame's scene,
  // its joint state and ground truth. Rendering and writing it need no lock (send), so in
  // real time a command arriving meanwhile applies at once instead of waiting behind a
  // render or a write, which would add to the slowest frames' end-to-end time.
  // kRepeat: the same frame again (same seq and stamps), when the first copy went
  // unanswered. kIdle: the camera between trials: the world held still, no grain in
  // view, no ground truth. kStateOnly: the joint-state tick between frames.
  enum class FrameKind { kTrial, kRepeat, kIdle, kStateOnly };
  struct Tick {
    FrameKind kind = FrameKind::kTrial;
    std::uint64_t seq = 0;
    std::uint64_t exposure_ns = 0;  // lockstep: the image clock's; 0: stamped when sent
    std::uint64_t trial_id = 0;
    msgs::JointState state;
    sim_render::Scene scene;
    msgs::GroundTruth truth;
  };

  Tick snapshot(FrameKind kind) {
    Tick t;
    t.kind = kind;
    t.trial_id = trial_id_;
    if (kind != FrameKind::kStateOnly) {
      const bool repeat = kind == FrameKind::kRepeat;
      t.seq = repeat ? frame_seq_ : ++frame_seq_;
      // Lockstep runs on the image clock: stamps advance by exactly one frame period per
      // frame, across trials, whatever the pipeline's pace, so the tracker's velocities
      // and the servo's timing see the same numbers in every run of a seed. Real time
      // stamps the wall clock when the frame is sent.
      if (config_.lockstep) {
        if (!repeat) {
          last_exposure_ns_ = image_clock_base_ns_ + image_time_ns_;
          image_time_ns_ += static_cast<std::uint64_t>(std::llround(1e9 / fps_));
        }
        t.exposure_ns = last_exposure_ns_;
      }
      // The sensor noise is picked by the frame's number within its trial, not by its
      // sequence number: that counts every frame the node has sent, so a trial's images
      // (and all that follows from them) would depend on the trials run before it.
      t.scene = make_scene(world_, t.seq - trial_first_seq_);
      if (kind == FrameKind::kIdle) t.scene.disc.enabled = false;
      if (kind == FrameKind::kTrial) fill_truth(t.seq, std::nullopt, t.truth);
    }
    fill_state(t.state);
    return t;
  }

  // Writes a tick: the joint state first (in lockstep stamped with the frame's exposure),
  // so the servo's reader wakes while the frame renders, not beside the tracker once the
  // frame is out (on two cores it would take the CPU the tracker is woken for, and delay
  // the frame's delivery to it); then the frame; then the ground truth.
  void send(const Tick& t) {
    states_.write(t.state);
    if (t.kind == FrameKind::kStateOnly) return;
    const std::uint64_t exposure = t.exposure_ns != 0 ? t.exposure_ns : monotonic_ns();
    msgs::Frame* frame = frames_.loan();
    if (frame == nullptr) {
      loan_failures_.add();
    } else {
      renderer_->render(t.scene,
                        std::span<std::uint8_t>(frame->data().data(), frame->data().size()));
      frame->width(static_cast<std::uint16_t>(t.scene.roi.width));
      frame->height(static_cast<std::uint16_t>(t.scene.roi.height));
      frame->roi_x(static_cast<std::uint16_t>(t.scene.roi.x));
      frame->roi_y(static_cast<std::uint16_t>(t.scene.roi.y));
      frame->sensor_width(static_cast<std::uint16_t>(renderer_->sensor().width));
      frame->sensor_height(static_cast<std::uint16_t>(renderer_->sensor().height));
      frame->exposure_us(static_cast<std::uint32_t>(scenario_->exposure_us));
      frame->trial_id(t.trial_id);
      frame->trace() = msgs::Trace{};
      frame->trace().frame_seq(t.seq);
      frame->trace().exposure_ns(exposure);
      frame->trace().frame_pub_ns(monotonic_ns());
      frames_.publish_loan(frame);
      frames_published_.add();
    }
    if (t.kind == FrameKind::kTrial) truth_.write(t.truth);
  }

  // Lockstep (and trial ends): the world's frame now, under the lock held by the caller.
  std::uint64_t publish_frame(FrameKind kind = FrameKind::kTrial) {
    const Tick t = snapshot(kind);
    send(t);
    return t.seq;
  }

  void fill_state(msgs::JointState& s) {
    s.last_applied(last_applied_);
    s.seq(++state_seq_);
    // On the image clock in lockstep: the state belongs to the frame just published.
    s.stamp_ns(config_.lockstep ? last_exposure_ns_ : monotonic_ns());
    s.model_hash(robot_.model_hash());
    const int n = robot_.num_actuated();
    s.count(static_cast<std::uint16_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.q()[k] = world_.q()[i];
      s.qdot()[k] = world_.qdot()[i];
      s.effort()[k] = world_.effort()[i];
    }
    const Truth& t = world_.truth();
    s.grip_opening(t.tip_gap);
    s.grip_force(t.squeeze);
    s.passive_angle(world_.passive().grip_angle);
  }

  void fill_truth(std::uint64_t seq, std::optional<msgs::TrialOutcome> final_outcome,
                  msgs::GroundTruth& g) const {
    const Truth& t = world_.truth();
    g.trial_id(trial_id_);
    g.seed(seed_);
    g.step(t.step);
    g.frame_seq(seq);
    g.sim_time(t.t);
    g.target_pos(vec(t.target_pos));
    g.target_vel(vec(t.target_vel));
    g.tip_pos(vec(t.tip_pos));
    g.tip_vel(vec(t.tip_vel));
    g.target_visible(t.target_visible);
    g.target_u(t.target_uv.x());
    g.target_v(t.target_uv.y());
    g.tip_u(t.tip_uv.x());
    g.tip_v(t.tip_uv.y());
    g.passive_angle(t.passive_angle);
    g.passive_rate(t.passive_rate);
    g.contact(to_msg(t.contact));
    g.tip_on_table(t.tip_on_table);
    g.grip_force(t.squeeze);
    g.tip_gap(t.tip_gap);
    g.outcome(final_outcome ? *final_outcome : to_msg(t.outcome));
    g.first_visible_time(t.first_visible_time);
    g.outcome_time(final_outcome ? t.t : t.outcome_time);
  }

  // A trial ends when the judge decides, or at the scenario's hard stop.
  bool trial_over() {
    if (world_.truth().outcome != Outcome::kRunning) return true;
    return world_.truth().t >= scenario_->duration_s;
  }

  void finish_trial() {
    if (world_.truth().outcome == Outcome::kRunning) {
      // The hard stop came first: the grain was never grasped in time.
      log_.warn("trial %llu: undecided at the %.2f s hard stop; reporting timeout",
                static_cast<unsigned long long>(trial_id_), scenario_->duration_s);
    }
    const std::uint64_t misses = lockstep_misses_.get() - misses_at_start_;
    if (config_.lockstep && misses > 0) {
      // Each one held the previous command for a frame: the trial no longer repeats.
      log_.warn("trial %llu: %llu of %llu frames had no command within the lockstep timeout",
                static_cast<unsigned long long>(trial_id_), static_cast<unsigned long long>(misses),
                static_cast<unsigned long long>(frame_index_));
    }
    publish_final();
    running_ = false;
  }

  // The trial's last ground truth: its outcome, or timeout when the hard stop came first.
  void publish_final() {
    const bool undecided = world_.truth().outcome == Outcome::kRunning;
    msgs::GroundTruth g;
    fill_truth(frame_seq_, undecided ? std::optional(msgs::OUTCOME_TIMEOUT) : std::nullopt, g);
    truth_.write(g);
  }

  // Each command sample, in the delivery thread (Reader::on_data). Taken before the
  // state is locked: Fast DDS holds the reader's mutex around the callback.
  void on_commands() {
    msgs::JointCommand c;
    while (commands_.take(c)) {
      std::lock_guard lock(state_mutex_);
      if (config_.lockstep) {
        lockstep_command(c);
      } else {
        realtime_command(c);
      }
    }
  }

  void lockstep_command(const msgs::JointCommand& c) {
    // Outside a trial, or not answering the frame waited for: a late or early command.
    if (!running_ || !gate_.command_arrived(c.trace().frame_seq())) {
      stale_.add();
      return;
    }
    apply(c, monotonic_ns());
    lockstep_advance();
  }

  void lockstep_publish() { gate_.frame_sent(publish_frame(), monotonic_ns()); }

  // The frame's command is in (or its wait timed out): the world moves one frame period
  // and the next frame goes out, unless the trial is over.
  void lockstep_advance() {
    watch_servo_status();
    ++frame_index_;
    world_.run_until(frame_time(frame_index_));
    if (trial_over()) {
      finish_trial();
      return;
    }
    lockstep_publish();
  }

  void check_lockstep_timeout() {
    if (gate_.poll(monotonic_ns()) != LockstepGate::State::kTimedOut) return;
    // A trial's first frame can go unanswered only because a link of the pipeline was
    // still matching (the first trial after start-up): the world has not moved yet, so
    // the same frame again keeps the trial repeatable. Later frames count a miss.
    if (frame_index_ == 0 && first_frame_repeats_ < kFirstFrameRepeats) {
      ++first_frame_repeats_;
      gate_.frame_sent(publish_frame(FrameKind::kRepeat), monotonic_ns());
      return;
    }
    lockstep_misses_.add();
    lockstep_advance();
  }

  // Real time: a command applies the moment it arrives, as the bridge forwards it: the
  // world is stepped lazily up to the wall-clock instant of arrival, then takes it.
  void realtime_command(const msgs::JointCommand& c) {
    if (!running_) return;
    const std::uint64_t now = monotonic_ns();
    if (stale_in_realtime(c, now)) {
      stale_.add();
      return;
    }
    // The world is stepped to the arrival (at most to the next tick) and takes the command
    // there: it is applied at `now`, what the bridge would stamp on forwarding it; the
    // stepping is the simulation catching up, not a delay of the hand.
    const double at_s = static_cast<double>(now - trial_start_ns_) / 1e9;
    world_.run_until(std::min(at_s, static_cast<double>(tick_) * tick_s_));
    if (apply(c, now)) {
      command_live_ = true;
      command_rx_ns_ = now;
    }
  }

  // Real time, as the bridge: no command applied for the deadline holds the hand (the
  // grip kept), instead of following the last velocity for ever when the servo dies.
  void hold_if_silent(std::uint64_t now_ns) {
    if (!command_live_ || now_ns - command_rx_ns_ <= config_.realtime_command_deadline_ns) return;
    command_live_ = false;
    hand_.mode = CommandMode::kHold;
    hand_.qdot_d.setZero();
    world_.set_command(hand_);
    deadline_holds_.add();
  }

  // One loop for the node's life, as the cell's devices stream: joint states at ~1 kHz
  // like the hardware bridge (hand/joint_state's deadline assumes it), a frame every
  // k-th tick at the camera rate; trial frames while a trial runs, idle frames between
  // trials (after the first), so every reader's deadline counts only real lateness.
  // A command applies the moment it arrives, as the bridge forwards it: the world is
  // stepped lazily up to the wall-clock instant of arrival, then takes the command.
  void realtime_run() {
    const int ticks_per_frame =
        std::max(1, static_cast<int>(std::lround(kStateRateHz / realtime_fps_)));
    tick_s_ = 1.0 / (realtime_fps_ * ticks_per_frame);
    const auto tick_ns = static_cast<std::uint64_t>(std::llround(tick_s_ * 1e9));
    log_.info("real time: %.0f fps, joint state every %.2f ms", realtime_fps_, tick_s_ * 1e3);
    std::uint64_t next = monotonic_ns();
    std::optional<Tick> out;
    while (!shutdown_.requested()) {
      common::sleep_until_ns(next);
      {
        std::lock_guard lock(state_mutex_);
        handle_trial_messages();
        if (starting_ && servo_ready_now()) {
          starting_ = false;
          running_ = true;
          tick_ = 0;
          trial_start_ns_ = monotonic_ns();
        }
        const bool frame_tick = tick_ % static_cast<std::uint64_t>(ticks_per_frame) == 0;
        out.reset();
        if (running_) {
          world_.run_until(static_cast<double>(tick_) * tick_s_);
          hold_if_silent(monotonic_ns());
          watch_servo_status();
          if (trial_over()) {
            // The trial's last tick still streams, as an idle one: a tick without a
            // joint state (and a frame) was a deadline miss at every boundary.
            finish_trial();
            out = snapshot(frame_tick ? FrameKind::kIdle : FrameKind::kStateOnly);
          } else {
            out = snapshot(frame_tick ? FrameKind::kTrial : FrameKind::kStateOnly);
          }
        } else if (renderer_) {
          out = snapshot(frame_tick ? FrameKind::kIdle : FrameKind::kStateOnly);
        }
        // Before the lock goes: a command arriving while this tick is sent steps the world
        // to its arrival, up to the next tick (realtime_command), not just to this one.
        ++tick_;
      }
      // Rendered and written unlocked: this thread alone changes the renderer (a trial's
      // start) and the frame and exposure bookkeeping.
      if (out) send(*out);
      // Behind by more than a tick (the machine stalled us): skip the lost ticks rather
      // than publish a burst; the readers' deadlines count the gap.
      next += tick_ns;
      const std::uint64_t now = monotonic_ns();
      const std::uint64_t skipped = now > next + tick_ns ? (now - next) / tick_ns : 0;
      next += skipped * tick_ns;
      if (skipped > 0) {
        ticks_skipped_.add(skipped);
        std::lock_guard lock(state_mutex_);
        if (running_) tick_ += skipped;
      }
    }
  }

  const SimConfig& config_;
  common::Logger& log_;
  rt::ShutdownSignal& shutdown_;
  model::RobotModel robot_;
  model::Camera camera_;
  model::GripModel grip_;
  World world_;
  LockstepGate gate_;
  std::uint64_t image_clock_base_ns_ = monotonic_ns();
  std::uint64_t image_time_ns_ = 0;
  std::uint64_t last_exposure_ns_ = 0;  // lockstep: the last frame's (repeats, joint state)
  rt::Node node_;
  rt::Writer<msgs::FramePubSubType> frames_;
  rt::Writer<msgs::JointStatePubSubType> states_;
  rt::Writer<msgs::GroundTruthPubSubType> truth_;
  rt::Reader<msgs::JointCommandPubSubType> commands_;
  rt::Reader<msgs::TrialControlPubSubType> trials_;
  rt::Reader<msgs::ServoStatusPubSubType> status_;
  rt::NamedCounter& rejected_;
  rt::NamedCounter& lockstep_misses_;
  rt::NamedCounter& stale_;
  rt::NamedCounter& deadline_holds_;
  rt::NamedCounter& loan_failures_;
  rt::NamedCounter& frames_published_;
  rt::NamedCounter& ticks_skipped_;
  rt::NamedCounter& trials_run_;
  std::map<std::string, Scenario> scenarios_;
  const Scenario* scenario_ = nullptr;
  std::unique_ptr<sim_render::Renderer> renderer_;
  HandCommand hand_;
  msgs::Trace last_applied_;
  // Guards the world, the hand command and the trial state: the command callback and this
  // node's thread both act on them. Lock order: a thread holding it never calls into
  // commands_.
  std::mutex state_mutex_;
  bool running_ = false;
  bool pending_start_ = false;        // lockstep: a trial started, waiting for the servo's reset
  bool publish_first_frame_ = false;  // lockstep: a trial started, frame 0 not sent yet
  int first_frame_repeats_ = 0;
  std::uint64_t tick_ = 0;  // real time: ticks of the joint-state clock since the trial start
  double tick_s_ = 0.001;
  std::uint64_t trial_start_ns_ = 0;
  bool starting_ = false;  // real time: reset, waiting for the servo's reset status
  std::uint64_t start_deadline_ns_ = 0;
  double realtime_fps_;
  double fps_ = 500.0;  // this trial's frame rate
  bool warned_fps_ = false;
  bool servo_failed_ = false;
  bool command_live_ = false;  // real time: a command applied within the deadline
  std::uint64_t command_rx_ns_ = 0;
  std::uint64_t trial_id_ = 0;
  std::uint64_t seed_ = 0;
  std::uint64_t frame_index_ = 0;
  std::uint64_t misses_at_start_ = 0;
  std::uint64_t frame_seq_ = 0;
  std::uint64_t trial_first_seq_ = 0;  // frame_seq_ when the trial started: its frame 1 is 1
  std::uint64_t state_seq_ = 0;
};

}  // namespace

int run_sim_node(const SimConfig& config, const runtime::NodeOptions& options, common::Logger& log,
                 runtime::ShutdownSignal& shutdown) {
  SimNode node(config, options, log, shutdown);
  return node.run();
}

}  // namespace tweezers::sim
