#pragma once
// What the browser dashboard shows, on plain data (no DDS, no sockets): the last minutes
// of per-topic rate and deadline misses, the latest report's stage histograms and
// per-reader misses, the servo's live state and the trial outcomes as they happen. The
// report loop and the delivery threads write it; the web server's threads render JSON
// from it and wait on it for news (server-sent events).
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "services/monitor/report.hpp"

namespace tweezers::monitor {

// servo/status as plain data; the enums as their IDL values (names in the JSON).
struct ServoView {
  std::uint64_t trial_id = 0;
  int strategy = 0;  // msgs::Strategy
  int phase = 0;
  int contact = 0;  // msgs::ContactState
  int grasp = 0;    // msgs::GraspState
  double gain = 0.0;
  double error_u = 0.0;
  double error_v = 0.0;
  double grip_force = 0.0;
  double min_singular_value = 0.0;
  std::uint32_t stale_features = 0;
  std::uint32_t saturated = 0;
  std::array<char, 65> reason{};  // fixed, so the delivery thread never allocates
};

// sim/ground_truth as far as trials go.
struct TrialView {
  std::uint64_t trial_id = 0;
  std::uint64_t seed = 0;
  int outcome = 0;  // msgs::TrialOutcome; 0 = running
  double sim_time = 0.0;
  double outcome_time = -1.0;
};

const char* strategy_name(int v) noexcept;
const char* contact_name(int v) noexcept;
const char* grasp_name(int v) noexcept;
const char* outcome_name(int v) noexcept;

class DashboardState {
 public:
  // history_points: report periods kept for the charts (300 at 1 s: five minutes).
  explicit DashboardState(std::size_t history_points = 300);

  // Report loop, once per period.
  void on_report(const Report& r);
  // Delivery threads (no allocation unless a trial starts or ends).
  void on_servo(const ServoView& s, std::uint64_t now_ns) noexcept;
  void on_trial(const TrialView& t, std::uint64_t now_ns);
  void on_camera_frame(std::uint64_t frame_seq) noexcept;

  // Everything, with the history: the first event of a new client.
  std::string snapshot_json(std::uint64_t now_ns) const;
  // The latest report's figures (one history point, histograms, readers, nodes).
  std::string report_json() const;
  // Servo, trials and camera counters, now.
  std::string live_json(std::uint64_t now_ns) const;

  struct Versions {
    std::uint64_t report = 0;
    std::uint64_t live = 0;
  };
  Versions versions() const;
  // Waits until a new report is in, or the timeout passes (live news is not signalled:
  // it comes at the servo's rate; a client looks at live.version when it wakes).
  Versions wait_for_news(const Versions& seen, std::chrono::milliseconds timeout) const;

 private:
  struct Point {
    double uptime_s = 0.0;
    std::vector<double> rate_hz;            // per topic, in topics_ order
    std::vector<std::uint64_t> missed;      // DDS misses in the period, per topic
    std::vector<std::uint64_t> gap_missed;  // arrival-gap periods, since start, per topic
  };
  struct TrialEvent {
    TrialView trial;
    double started_uptime_s = 0.0;
    double ended_uptime_s = -1.0;
  };
  void write_point(common::JsonWriter& j, const Point& p) const;
  void write_live(common::JsonWriter& j, std::uint64_t now_ns) const;
  double uptime_at(std::uint64_t now_ns) const noexcept;

  std::size_t history_points_;
  mutable std::mutex mutex_;
  mutable std::condition_variable news_;
  Versions versions_;
  std::vector<std::string> topics_;
  std::deque<Point> history_;
  std::string report_json_ = "{}";
  std::uint64_t start_ns_ = 0;  // the monitor's clock at uptime 0
  ServoView servo_;
  std::uint64_t servo_received_ns_ = 0;
  std::uint64_t servo_samples_ = 0;
  std::deque<TrialEvent> trials_;  // newest last, bounded
  std::array<std::uint64_t, 8> outcome_counts_{};
  std::uint64_t camera_frames_ = 0;
  std::uint64_t camera_seq_ = 0;
};

}  // namespace tweezers::monitor
