#pragma once
// The monitor's HTTP server (cpp-httplib, a thread per connection from a pool): the
// dashboard page and its assets (built into the binary), GET /metrics (Prometheus text),
// GET /events (server-sent events: a snapshot, then a report event per report period and
// a live event at most every 250 ms while the servo or a trial changes), GET /camera.jpg
// (the latest downsampled frame; ?after=ID waits up to 1 s for a newer one), GET
// /api/state (the snapshot as plain JSON). Every
// answer is rendered from state the report loop and the delivery threads keep, so a
// client never reaches the DDS side and the DDS side never waits on a client.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "services/monitor/camera_view.hpp"
#include "services/monitor/dashboard_state.hpp"

namespace httplib {
class Server;
}

namespace tweezers::monitor {

class WebServer {
 public:
  // Binds and listens at once (throws std::runtime_error naming the address on
  // failure); port 0 picks a free port (see port()). camera may be null (no view).
  WebServer(const std::string& bind_address, int port, const DashboardState& state,
            CameraView* camera);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  void publish_metrics(std::string text);
  int port() const noexcept { return port_; }
  std::uint64_t requests() const noexcept { return requests_.load(); }
  int event_streams() const noexcept { return streams_.load(); }

 private:
  void routes();
  void route_events();
  const DashboardState& state_;
  CameraView* camera_;
  std::unique_ptr<httplib::Server> server_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> requests_{0};
  std::atomic<int> streams_{0};
  std::mutex metrics_mutex_;
  std::string metrics_;
  std::thread thread_;
};

}  // namespace tweezers::monitor
