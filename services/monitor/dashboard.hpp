#pragma once
// Everything --http-port serves, and the DDS side of it: the taps turn the samples the
// monitor reads into the plain data of DashboardState and CameraView, in the delivery
// threads (taps.hpp's rules).
#include <string>

#include "services/monitor/camera_view.hpp"
#include "services/monitor/dashboard_state.hpp"
#include "services/monitor/report.hpp"
#include "services/monitor/taps.hpp"
#include "services/monitor/web_server.hpp"

namespace tweezers::monitor {

// state and camera (null: no camera view) must outlive the taps.
Taps make_dashboard_taps(DashboardState& state, CameraView* camera);

// The camera view's rate and size: a browser's view, not a recording.
inline constexpr double kCameraViewFps = 10.0;
inline constexpr int kCameraViewWidth = 480;

class Dashboard {
 public:
  // Listens at once (WebServer's errors).
  Dashboard(const std::string& bind_address, int port);
  // For TopicWatchers, which must be gone before this object.
  Taps taps() { return make_dashboard_taps(state_, &camera_); }
  // Report loop: the page's figures and the /metrics text.
  void publish(const Report& report, std::string metrics_text);
  int port() const noexcept { return server_.port(); }

 private:
  DashboardState state_;
  CameraView camera_;
  WebServer server_;  // last: its threads read the others
};

}  // namespace tweezers::monitor
