#pragma once
// One connection to a GigE Vision / USB3 Vision camera through Aravis 0.8: the camera
// opened and configured from the grabber's settings (every feature checked against the
// camera's own range), a stream with a pool of buffers allocated once, acquisition
// running. Losing the camera means dropping the session and opening a new one.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "services/frame_grabber/aravis_factory.hpp"
#include "services/frame_grabber/config.hpp"
#include "services/frame_grabber/genicam_checks.hpp"

// Aravis's C types, kept out of the grabber's other files.
struct _ArvCamera;
struct _ArvStream;
struct _ArvBuffer;

namespace tweezers::frame_grabber {

struct CameraGeometry {
  std::string id;  // as arv_get_device_id gives it
  int width = 0, height = 0, x = 0, y = 0;
  int sensor_width = 0, sensor_height = 0;
  PixelDepth depth = PixelDepth::k8;
  std::uint32_t exposure_us = 0;  // as the camera reports it
  bool gige = false;
  bool trigger = false;  // TriggerMode On: no frame for a while is not a fault
  std::size_t payload = 0;
};

// Host stamps of a buffer, taken by Aravis's stream thread (the grabber's time base).
struct BufferStamps {
  std::uint64_t complete_ns = 0;  // the buffer was complete (0: not stamped)
};

// Per pool buffer, written by Aravis's stream thread.
struct BufferSlot {
  std::atomic<std::uint64_t> complete_ns{0};
};

class AravisSession {
 public:
  // Opens config.location ("any": the first camera found), configures it and allocates
  // the pool. Throws SourceError naming the camera and what failed.
  static std::unique_ptr<AravisSession> open(const SourceConfig& config);
  // AcquisitionStart: separate, so no frame waits in the pool while the node starts.
  void start();
  AravisSession(const AravisSession&) = delete;
  AravisSession& operator=(const AravisSession&) = delete;
  // Stops acquisition and releases the camera: on a camera that is gone, Aravis's
  // register writes time out, which takes seconds (AravisSource does it off the grab thread).
  ~AravisSession();

  // The next filled buffer (complete or not), or nullptr after timeout_us.
  _ArvBuffer* pop(std::uint64_t timeout_us) noexcept;
  void requeue(_ArvBuffer* buffer) noexcept;
  BufferStamps stamps(_ArvBuffer* buffer) const noexcept;
  const CameraGeometry& geometry() const noexcept { return geometry_; }
  // Aravis's heartbeat lost the camera's control channel.
  bool control_lost() const noexcept { return control_lost_.load(std::memory_order_relaxed); }

 private:
  AravisSession() = default;
  void start_stream(const AravisSettings& settings);

  _ArvCamera* camera_ = nullptr;
  _ArvStream* stream_ = nullptr;
  CameraGeometry geometry_;
  std::vector<std::uint8_t> memory_;  // the pool: buffers * payload, allocated once
  std::unique_ptr<BufferSlot[]> slots_;
  std::vector<_ArvBuffer*> buffers_;
  std::atomic<bool> control_lost_{false};
  bool acquiring_ = false;
};

// Configures an opened camera (aravis_configure.cpp); throws SourceError.
CameraGeometry configure_camera(_ArvCamera* camera, const SourceConfig& config);

}  // namespace tweezers::frame_grabber
