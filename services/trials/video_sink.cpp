#include "services/trials/video_sink.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "common/clock.hpp"

namespace tweezers::trials {

namespace {

constexpr std::uint64_t kSideWaitNs = 100'000'000;  // a frame's side data: at most this late

// The newest entry at or before seq (at or after `from`), or nullptr.
template <class T>
const T* latest_until(const std::map<std::uint64_t, T>& m, std::uint64_t seq, std::uint64_t from) {
  auto it = m.upper_bound(seq);
  if (it == m.begin()) return nullptr;
  --it;
  return it->first >= from ? &it->second : nullptr;
}

// Forgets what is older than the newest entry at or before seq.
template <class T>
void prune_before(std::map<std::uint64_t, T>& m, std::uint64_t seq) {
  auto it = m.upper_bound(seq);
  if (it == m.begin()) return;
  m.erase(m.begin(), std::prev(it));
}

template <class T>
bool reached(const std::map<std::uint64_t, T>& m, std::uint64_t seq) {
  return !m.empty() && m.rbegin()->first >= seq;
}

std::string padded(std::size_t n) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%03zu", n);
  return buf;
}

}  // namespace

struct VideoSink::Open {
  Open(TrialInfo i, const FilmstripOptions& strip_options)
      : info(std::move(i)), strip(strip_options) {}
  TrialInfo info;
  std::string title;
  std::optional<Mp4File> mp4;
  Filmstrip strip;
  std::uint64_t first_seq = 0;
  std::uint64_t last_seq = 0;
  bool decided = false;    // the outcome's frame was drawn
  double timed_t_s = 0.0;  // the last frame with ground truth: its sim time and exposure
  std::uint64_t timed_exposure_ns = 0;
  FrameState last;
  Placement last_place;
  cv::Mat last_gray;  // for the video's closing hold on the outcome
};

std::string format_video_stats(const VideoStats& s, const std::string& dir) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "video: %zu videos, %zu filmstrips of %zu trials in %s; frames: %llu drawn, "
                "%llu dropped (queue full, peak %zu slots), %llu missing from a trial's "
                "sequence (the dropped included), %llu late, %llu without features (no markers), "
                "%llu without ground truth (timed by their exposure)",
                s.videos, s.filmstrips, s.trials, dir.c_str(),
                static_cast<unsigned long long>(s.frames_drawn),
                static_cast<unsigned long long>(s.frames_dropped), s.queue_peak,
                static_cast<unsigned long long>(s.frames_missed),
                static_cast<unsigned long long>(s.frames_late),
                static_cast<unsigned long long>(s.frames_without_features),
                static_cast<unsigned long long>(s.frames_untimed));
  std::string out = buf;
  if (s.trials_skipped > 0) {
    out += "; " + std::to_string(s.trials_skipped) +
           " trials not recorded (the previous one was still being encoded)";
  }
  return out + "\n";
}

VideoSink::VideoSink(VideoOptions options, FrameQueue& queue, SidePoll poll)
    : o_(std::move(options)), queue_(queue), poll_(std::move(poll)), thread_([this] { run(); }) {}

VideoSink::~VideoSink() {
  if (thread_.joinable()) stop();
}

bool VideoSink::begin_trial(const TrialInfo& t, std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  ++begun_;
  if (!done_.wait_for(lock, wait, [this] { return !active_.has_value(); })) {
    ++skipped_;
    return false;
  }
  active_ = t;
  ended_ = false;
  accepting_.store(t.trial_id, std::memory_order_release);
  return true;
}

void VideoSink::end_trial(std::uint64_t trial_id, const std::string& outcome, bool grasped) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!active_ || active_->trial_id != trial_id) return;
  accepting_.store(0, std::memory_order_release);
  ended_ = true;
  end_outcome_ = outcome;
  end_grasped_ = grasped;
}

VideoStats VideoSink::stop() {
  accepting_.store(0, std::memory_order_release);
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  VideoStats s = stats_;
  std::lock_guard<std::mutex> lock(mutex_);
  s.trials = begun_;
  s.trials_skipped = skipped_;
  s.frames_dropped = queue_.dropped();
  s.queue_peak = queue_.peak_in_use();
  return s;
}

bool VideoSink::active_ended(std::string& outcome, bool& grasped) {
  std::lock_guard<std::mutex> lock(mutex_);
  outcome = end_outcome_;
  grasped = end_grasped_;
  return active_.has_value() && ended_;
}

void VideoSink::run() {
  for (;;) {
    FrameSlot* slot = queue_.pop(std::chrono::milliseconds(20));
    if (slot != nullptr) {
      try {
        process(*slot);
      } catch (const std::exception& e) {
        // A frame that cannot be drawn or written ends its trial's video, not the run.
        stats_.errors.push_back("frame " + std::to_string(slot->frame_seq) + ": " + e.what());
        if (open_) open_->mp4.reset();
      }
      queue_.release(slot);
      continue;
    }
    std::string outcome;
    bool grasped = false;
    const bool ended = active_ended(outcome, grasped);
    if (ended || stop_.load()) finish_trial();
    if (stop_.load()) return;
  }
}

void VideoSink::process(FrameSlot& slot) {
  std::optional<TrialInfo> info;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (active_ && active_->trial_id == slot.trial_id) info = active_;
  }
  if (!info) {
    ++stats_.frames_late;
    return;
  }
  if (!open_ || open_->info.trial_id != slot.trial_id) open_trial(*info, slot);
  if (open_->last_seq != 0 && slot.frame_seq > open_->last_seq + 1) {
    stats_.frames_missed += slot.frame_seq - open_->last_seq - 1;
  }
  if (slot.frame_seq > open_->last_seq) open_->last_seq = slot.frame_seq;
  await_side_data(slot);
  const std::optional<FrameState> state = state_for(slot);
  if (!state) return;
  const cv::Mat gray(slot.height, slot.width, CV_8UC1, slot.pixels.data());
  if (open_->mp4) open_->mp4->write(draw_video_frame(gray, slot.place, *state, open_->title));
  if (o_.filmstrip) open_->strip.offer(gray, slot.place, *state);
  if (o_.video) gray.copyTo(open_->last_gray);
  open_->last = *state;
  open_->last_place = slot.place;
  open_->decided = !state->outcome.empty();
  ++stats_.frames_drawn;
}

void VideoSink::await_side_data(const FrameSlot& slot) {
  const std::uint64_t seq = slot.frame_seq;
  for (;;) {
    poll_(side_);
    if (reached(side_.truth, seq) && reached(side_.features, seq) && reached(side_.status, seq))
      return;
    if (common::monotonic_ns() >= slot.arrived_ns + kSideWaitNs) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::optional<FrameState> VideoSink::state_for(const FrameSlot& slot) {
  Open& t = *open_;
  // Frames after the outcome's are the sim's between trials, not this trial's.
  if (t.decided) return std::nullopt;
  const std::uint64_t seq = slot.frame_seq;
  FrameState s;
  const auto truth = side_.truth.find(seq);
  if (truth != side_.truth.end() && truth->second.trial_id == t.info.trial_id) {
    s.t_s = truth->second.t_s;
    s.outcome = truth->second.outcome;
    s.grasped = truth->second.grasped;
    s.true_target = truth->second.target;
    s.true_tip = truth->second.tip;
    t.timed_t_s = s.t_s;
    t.timed_exposure_ns = slot.exposure_ns;
  } else {
    // The sim's time advances with the exposure stamps (the image clock in lockstep).
    const double since = t.timed_exposure_ns != 0 && slot.exposure_ns >= t.timed_exposure_ns
                             ? static_cast<double>(slot.exposure_ns - t.timed_exposure_ns) * 1e-9
                             : 0.0;
    s.t_s = t.timed_t_s + since;
    ++stats_.frames_untimed;
  }
  // Only this frame's own features: an older estimate drawn on a newer frame sits beside
  // a moving grain, as if the tracker were off.
  if (const auto f = side_.features.find(seq); f != side_.features.end()) {
    s.target = f->second.target;
    s.tip = f->second.tip;
    s.target_radius_px = f->second.target_radius_px;
    s.features_known = true;
  } else {
    ++stats_.frames_without_features;
  }
  if (const StatusSample* st = latest_until(side_.status, seq, t.first_seq);
      st != nullptr && st->trial_id == t.info.trial_id) {
    s.servo_known = true;
    s.strategy = st->strategy;
    s.phase = st->phase;
    s.grasp = st->grasp;
  }
  prune_before(side_.truth, seq);
  prune_before(side_.features, seq);
  prune_before(side_.status, seq);
  return s;
}

void VideoSink::open_trial(const TrialInfo& info, const FrameSlot& first) {
  if (open_) close_files(*open_);
  open_ = std::make_unique<Open>(info, o_.strip);
  open_->first_seq = first.frame_seq;
  open_->title = info.scenario + "  trial " + std::to_string(info.index) + "  seed " +
                 std::to_string(info.seed);
  if (!o_.video) return;
  const std::string path = o_.dir + "/video_" + info.scenario + "_" + padded(info.index) + ".mp4";
  try {
    // 4:2:0 encoders want even sides.
    open_->mp4.emplace(path, o_.codec, o_.fps, cv::Size(first.width & ~1, first.height & ~1));
  } catch (const VideoError& e) {
    stats_.errors.push_back(e.what());
  }
}

void VideoSink::finish_trial() {
  if (open_) close_files(*open_);
  open_.reset();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    active_.reset();
    ended_ = false;
  }
  done_.notify_all();
}

void VideoSink::close_files(Open& t) {
  std::string fallback;
  bool fallback_grasped = false;
  active_ended(fallback, fallback_grasped);
  FrameState final_state = t.last;
  if (final_state.outcome.empty()) {
    final_state.outcome = fallback.empty() ? std::string("stopped") : fallback;
    final_state.grasped = fallback_grasped;
  }
  const std::string name = t.info.scenario + "_" + padded(t.info.index);
  if (t.mp4) {
    try {
      // The last frame held a second, the outcome on it: at 50 fps one frame would flash by.
      if (!t.last_gray.empty()) {
        const cv::Mat bgr = draw_video_frame(t.last_gray, t.last_place, final_state, t.title);
        for (int i = 0; i < static_cast<int>(o_.fps); ++i) t.mp4->write(bgr);
      }
      t.mp4->close();
      stats_.files.push_back(t.mp4->path());
      ++stats_.videos;
    } catch (const std::exception& e) {
      stats_.errors.push_back(e.what());
    }
    t.mp4.reset();
  }
  if (!o_.filmstrip || t.strip.panels() == 0) return;
  const auto sight = t.strip.first_sight();
  char when[64] = ", target never tracked";
  if (sight)
    std::snprintf(when, sizeof when, ", %.0f ms after first sight",
                  (final_state.t_s - *sight) * 1e3);
  char title[256];
  std::snprintf(title, sizeof title,
                "%s #%zu (seed %llu): %s at t = %.3f s%s; a panel every %.0f ms",
                t.info.scenario.c_str(), t.info.index, static_cast<unsigned long long>(t.info.seed),
                final_state.outcome.c_str(), final_state.t_s, when, o_.strip.step_s * 1e3);
  const std::string path = o_.dir + "/filmstrip_" + name + ".png";
  try {
    write_png(path, t.strip.compose(title));
    stats_.files.push_back(path);
    ++stats_.filmstrips;
  } catch (const std::exception& e) {
    stats_.errors.push_back(e.what());
  }
}

}  // namespace tweezers::trials
