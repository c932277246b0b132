#include "services/monitor/dashboard_state.hpp"

#include <cstring>
#include <initializer_list>

#include "services/monitor/miss_json.hpp"

namespace tweezers::monitor {

namespace {

constexpr std::size_t kMaxTrials = 40;

const char* name_of(int v, std::initializer_list<const char*> names) noexcept {
  if (v < 0 || static_cast<std::size_t>(v) >= names.size()) return "unknown";
  return names.begin()[v];
}

void write_buckets(common::JsonWriter& j, const LatencyBucketCounts& b) {
  j.begin_array();
  for (const auto c : b) j.value(static_cast<unsigned long long>(c));
  j.end_array();
}

void write_summary(common::JsonWriter& j, const LatencySummary& s) {
  j.key("count").value(s.count).key("p50_us").value(s.p50_us).key("p99_us").value(s.p99_us);
  j.key("max_us").value(s.max_us).key("mean_us").value(s.mean_us);
}

std::string render_report(const Report& r) {
  common::JsonWriter j;
  j.begin_object().key("uptime_s").value(r.uptime_s).key("time_base").value(r.time_base);
  j.key("bounds_us").begin_array();
  for (const auto b : common::kLatencyBoundsNs) j.value(static_cast<double>(b) / 1e3);
  j.end_array();
  j.key("topics").begin_array();
  for (const auto& t : r.topics) {
    j.begin_object().key("topic").value(t.topic).key("rate_hz").value(t.rate_hz);
    j.key("deadline_ms").value(t.deadline_ms).key("missed").value(t.deadline_missed_period);
    j.key("missed_total").value(t.total.deadline_missed).key("gap_missed").value(t.gap_missed);
    j.key("max_gap_ms").value(t.max_gap_ms).key("samples").value(t.total.samples);
    j.key("alive_writers").value(t.total.alive_writers);
    j.key("samples_lost").value(t.total.samples_lost).end_object();
  }
  // The same series as tweezers_deadline_misses_total, and the latest misses one by one.
  j.end_array().key("readers");
  write_reader_misses(j, r.readers);
  j.key("misses");
  write_miss_summary(j, r.misses, 20);
  j.key("misses_beyond_timer_floor").value(misses_beyond_timer_floor(r.misses));
  j.key("misses_cell").value(cell_misses(r.misses));
  j.key("stages").begin_array();
  for (const auto& s : r.stages) {
    j.begin_object().key("stage").value(s.stage);
    write_summary(j, s.period);
    j.key("total_count").value(s.total.count).key("total_p99_us").value(s.total.p99_us);
    j.key("buckets");
    write_buckets(j, s.period_buckets);
    j.key("total_buckets");
    write_buckets(j, s.total_buckets);
    j.end_object();
  }
  j.end_array().key("nodes").begin_array();
  for (const auto& n : r.nodes) {
    j.begin_object().key("node").value(n.node).key("age_s").value(n.age_s);
    j.key("loop_iterations").value(n.loop_iterations).key("loop_overruns").value(n.loop_overruns);
    j.key("lateness_p99_us").value(n.loop_lateness_p99_us);
    j.key("lateness_max_us").value(n.loop_lateness_max_us).end_object();
  }
  j.end_array().end_object();
  return j.str();
}

}  // namespace

const char* strategy_name(int v) noexcept {
  return name_of(v, {"none", "plane", "upward", "downward"});
}
const char* contact_name(int v) noexcept {
  return name_of(v, {"soft finger", "point", "sliding"});
}
const char* grasp_name(int v) noexcept {
  return name_of(v, {"wait", "approach", "close", "verify", "done", "failed"});
}
const char* outcome_name(int v) noexcept {
  return name_of(v, {"running", "grasped", "flipped", "missed", "dropped", "timeout", "lost"});
}

DashboardState::DashboardState(std::size_t history_points) : history_points_(history_points) {}

void DashboardState::on_report(const Report& r) {
  Point p;
  p.uptime_s = r.uptime_s;
  std::vector<std::string> names;
  for (const auto& t : r.topics) {
    names.push_back(t.topic);
    p.rate_hz.push_back(t.rate_hz);
    p.missed.push_back(t.deadline_missed_period);
    p.gap_missed.push_back(t.gap_missed);
  }
  std::string json = render_report(r);
  {
    std::lock_guard lock(mutex_);
    if (names != topics_) {  // the topics changed: the old points no longer line up
      topics_ = std::move(names);
      history_.clear();
    }
    history_.push_back(std::move(p));
    while (history_.size() > history_points_) history_.pop_front();
    report_json_ = std::move(json);
    const auto up = static_cast<std::uint64_t>(r.uptime_s * 1e9);
    start_ns_ = r.stamp_ns > up ? r.stamp_ns - up : 0;
    ++versions_.report;
  }
  news_.notify_all();
}

void DashboardState::on_servo(const ServoView& s, std::uint64_t now_ns) noexcept {
  std::lock_guard lock(mutex_);
  servo_ = s;
  servo_received_ns_ = now_ns;
  ++servo_samples_;
  ++versions_.live;
}

void DashboardState::on_trial(const TrialView& t, std::uint64_t now_ns) {
  std::lock_guard lock(mutex_);
  if (t.trial_id == 0) return;  // the sim between trials
  TrialEvent* last = trials_.empty() ? nullptr : &trials_.back();
  if (last == nullptr || last->trial.trial_id != t.trial_id) {
    trials_.push_back({t, uptime_at(now_ns), t.outcome != 0 ? uptime_at(now_ns) : -1.0});
    if (t.outcome >= 0 && static_cast<std::size_t>(t.outcome) < outcome_counts_.size() &&
        t.outcome != 0) {
      ++outcome_counts_[static_cast<std::size_t>(t.outcome)];
    }
    while (trials_.size() > kMaxTrials) trials_.pop_front();
    ++versions_.live;
    return;
  }
  const bool ended_now = last->trial.outcome == 0 && t.outcome != 0;
  last->trial.sim_time = t.sim_time;
  if (last->trial.outcome == t.outcome) return;
  last->trial = t;
  if (ended_now) {
    last->ended_uptime_s = uptime_at(now_ns);
    if (static_cast<std::size_t>(t.outcome) < outcome_counts_.size()) {
      ++outcome_counts_[static_cast<std::size_t>(t.outcome)];
    }
  }
  ++versions_.live;
}

void DashboardState::on_camera_frame(std::uint64_t frame_seq) noexcept {
  std::lock_guard lock(mutex_);
  ++camera_frames_;
  camera_seq_ = frame_seq;
  ++versions_.live;
}

double DashboardState::uptime_at(std::uint64_t now_ns) const noexcept {
  return now_ns > start_ns_ && start_ns_ != 0 ? static_cast<double>(now_ns - start_ns_) / 1e9 : 0.0;
}

void DashboardState::write_point(common::JsonWriter& j, const Point& p) const {
  j.begin_object().key("uptime_s").value(p.uptime_s);
  j.key("rate_hz").array(p.rate_hz);
  j.key("missed").begin_array();
  for (const auto m : p.missed) j.value(static_cast<unsigned long long>(m));
  j.end_array().key("gap_missed").begin_array();
  for (const auto m : p.gap_missed) j.value(static_cast<unsigned long long>(m));
  j.end_array().end_object();
}

void DashboardState::write_live(common::JsonWriter& j, std::uint64_t now_ns) const {
  j.begin_object().key("version").value(versions_.live).key("servo").begin_object();
  j.key("samples").value(servo_samples_);
  if (servo_samples_ > 0) {
    const double age =
        now_ns > servo_received_ns_ ? static_cast<double>(now_ns - servo_received_ns_) / 1e9 : 0.0;
    j.key("age_s").value(age).key("trial_id").value(servo_.trial_id);
    j.key("strategy").value(strategy_name(servo_.strategy)).key("phase").value(servo_.phase);
    j.key("grasp")
        .value(grasp_name(servo_.grasp))
        .key("contact")
        .value(contact_name(servo_.contact));
    j.key("gain").value(servo_.gain).key("error_u").value(servo_.error_u);
    j.key("error_v").value(servo_.error_v).key("grip_force").value(servo_.grip_force);
    j.key("min_singular_value").value(servo_.min_singular_value);
    j.key("stale_features").value(servo_.stale_features).key("saturated").value(servo_.saturated);
    j.key("reason").value(std::string_view(servo_.reason.data(),
                                           strnlen(servo_.reason.data(), servo_.reason.size())));
  }
  j.end_object().key("trials").begin_array();
  for (auto it = trials_.rbegin(); it != trials_.rend(); ++it) {
    j.begin_object().key("trial_id").value(it->trial.trial_id).key("seed").value(it->trial.seed);
    j.key("outcome").value(outcome_name(it->trial.outcome));
    j.key("sim_time").value(it->trial.sim_time).key("outcome_time").value(it->trial.outcome_time);
    j.key("started_s").value(it->started_uptime_s).key("ended_s").value(it->ended_uptime_s);
    j.end_object();
  }
  j.end_array().key("outcomes").begin_object();
  for (std::size_t i = 1; i < 7; ++i) {
    j.key(outcome_name(static_cast<int>(i))).value(outcome_counts_[i]);
  }
  j.end_object().key("camera").begin_object().key("frames").value(camera_frames_);
  j.key("seq").value(camera_seq_).end_object();
  j.end_object();
}

std::string DashboardState::snapshot_json(std::uint64_t now_ns) const {
  std::lock_guard lock(mutex_);
  common::JsonWriter j;
  j.begin_object().key("topics").array(topics_).key("history").begin_array();
  for (const auto& p : history_) write_point(j, p);
  j.end_array().key("report").raw(report_json_).key("live");
  write_live(j, now_ns);
  j.end_object();
  return j.str();
}

std::string DashboardState::report_json() const {
  std::lock_guard lock(mutex_);
  common::JsonWriter j;
  j.begin_object().key("topics").array(topics_).key("point");
  if (history_.empty()) {
    j.null();
  } else {
    write_point(j, history_.back());
  }
  j.key("report").raw(report_json_).end_object();
  return j.str();
}

std::string DashboardState::live_json(std::uint64_t now_ns) const {
  std::lock_guard lock(mutex_);
  common::JsonWriter j;
  write_live(j, now_ns);
  return j.str();
}

DashboardState::Versions DashboardState::versions() const {
  std::lock_guard lock(mutex_);
  return versions_;
}

DashboardState::Versions DashboardState::wait_for_news(const Versions& seen,
                                                       std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  news_.wait_for(lock, timeout, [&] { return versions_.report != seen.report; });
  return versions_;
}

}  // namespace tweezers::monitor
