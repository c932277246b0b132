#include "services/monitor/dashboard.hpp"

#include <algorithm>

#include "common/clock.hpp"

namespace tweezers::monitor {

namespace {

// DashboardState names the enums by their IDL values.
static_assert(msgs::STRATEGY_NONE == 0 && msgs::STRATEGY_DOWNWARD == 3);
static_assert(msgs::CONTACT_SOFT_FINGER == 0 && msgs::CONTACT_SLIDING == 2);
static_assert(msgs::GRASP_WAIT == 0 && msgs::GRASP_FAILED == 5);
static_assert(msgs::OUTCOME_RUNNING == 0 && msgs::OUTCOME_LOST == 6);

ServoView servo_view(const msgs::ServoStatus& s) noexcept {
  ServoView v;
  v.trial_id = s.trial_id();
  v.strategy = static_cast<int>(s.strategy());
  v.phase = s.phase();
  v.contact = static_cast<int>(s.contact());
  v.grasp = static_cast<int>(s.grasp());
  v.gain = s.gain();
  v.error_u = s.error_u();
  v.error_v = s.error_v();
  v.grip_force = s.grip_force();
  v.min_singular_value = s.min_singular_value();
  v.stale_features = s.stale_features();
  v.saturated = s.saturated();
  const auto& reason = s.reason();
  const std::size_t n = std::min(reason.size(), v.reason.size() - 1);
  std::copy_n(reason.c_str(), n, v.reason.begin());
  return v;
}

}  // namespace

Taps make_dashboard_taps(DashboardState& state, CameraView* camera) {
  Taps taps;
  taps.servo_status = [&state](const msgs::ServoStatus& s) {
    state.on_servo(servo_view(s), common::monotonic_ns());
  };
  taps.ground_truth = [&state](const msgs::GroundTruth& g) {
    state.on_trial(
        {g.trial_id(), g.seed(), static_cast<int>(g.outcome()), g.sim_time(), g.outcome_time()},
        common::monotonic_ns());
  };
  if (camera == nullptr) return taps;
  taps.frame = [&state, camera](const msgs::Frame& f) {
    const FrameView view{f.data().data(), f.width(), f.height(),
                         f.roi_x(),       f.roi_y(), f.trace().frame_seq()};
    if (camera->offer(view, common::monotonic_ns())) state.on_camera_frame(view.seq);
  };
  taps.features = [camera](const msgs::Features& f) {
    camera->on_features({f.target().valid(), f.target().u(), f.target().v(), f.target_radius_px(),
                         f.tip().valid(), f.tip().u(), f.tip().v(), f.trace().frame_seq()});
  };
  return taps;
}

Dashboard::Dashboard(const std::string& bind_address, int port)
    : camera_(msgs::FRAME_MAX_BYTES, kCameraViewFps, kCameraViewWidth),
      server_(bind_address, port, state_, &camera_) {}

void Dashboard::publish(const Report& report, std::string metrics_text) {
  state_.on_report(report);
  server_.publish_metrics(std::move(metrics_text));
}

}  // namespace tweezers::monitor
