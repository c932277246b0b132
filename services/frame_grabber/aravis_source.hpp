#pragma once
// A GigE Vision / USB3 Vision camera through Aravis as a FrameSource. grab() waits for the
// next complete buffer, copies it into the caller's buffer (the loaned camera/frame
// sample) as mono8, stamps its exposure from the camera's clock mapped to the host's,
// and carries the camera's frame id. Incomplete buffers are counted, never returned.
// A camera silent for a deadline is a fault; silent longer, or lost by Aravis's
// heartbeat, it is reopened with backoff, in this process.
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "services/frame_grabber/aravis_session.hpp"
#include "services/frame_grabber/camera_clock.hpp"
#include "services/frame_grabber/frame_ids.hpp"
#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

class AravisSource final : public FrameSource {
 public:
  // Opens the camera (throws SourceError naming the camera, feature and range refused).
  explicit AravisSource(SourceConfig config);
  ~AravisSource() override;
  GrabStatus grab(std::span<std::uint8_t> out, FrameInfo& info) override;
  const std::string& error() const override { return error_; }
  std::string describe() const override;
  const SourceHealth* health() const override { return &health_; }
  const CameraClock& clock() const { return clock_; }

 private:
  GrabStatus on_timeout(std::uint64_t now_ns);
  GrabStatus deliver(_ArvBuffer* buffer, std::span<std::uint8_t> out, FrameInfo& info);
  bool reconnect();
  void drop_session(std::uint64_t now_ns, const std::string& why);
  void set_fault(bool on, std::uint64_t now_ns);

  SourceConfig config_;
  std::unique_ptr<AravisSession> session_;
  CameraGeometry geometry_;  // of the last session
  SourceHealth health_;
  CameraClock clock_;
  FrameIdTracker ids_;
  std::string error_;
  std::uint64_t timeout_ns_;
  std::uint64_t stall_reconnect_ns_;
  std::uint64_t backoff_ns_;
  std::uint64_t next_attempt_ns_ = 0;
  std::uint64_t last_frame_ns_ = 0;  // or the session's start
  std::uint64_t fault_since_ns_ = 0;
  std::uint64_t index_ = 0;
  bool started_ = false;     // acquisition runs on this session
  bool first_frame_ = true;  // none yet from this session: silence allowed is longer
  // Sessions of a lost camera, released off the grab thread (it takes seconds).
  std::vector<std::thread> reapers_;
};

}  // namespace tweezers::frame_grabber
