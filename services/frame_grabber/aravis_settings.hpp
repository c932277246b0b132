#pragma once
// The `aravis:` block of config/services/frame_grabber.yaml: how a GigE Vision or USB3
// Vision camera is set up. The ROI (roi:), the exposure (exposure_us) and the frame rate
// (rate_hz) are the grabber's own keys; these are the rest. Checked here for form only:
// the camera's own ranges are checked when it is opened.
#include <cstdint>
#include <string>

#include "common/config.hpp"

namespace tweezers::frame_grabber {

struct AravisSettings {
  std::string pixel_format = "Mono8";    // Mono8, Mono10, Mono12, Mono16
  std::string trigger_mode = "Off";      // Off: free running at rate_hz; On: TriggerSource
  std::string trigger_source;            // e.g. Line1, Software; "" leaves the camera's
  std::int64_t packet_size = 0;          // GigE bytes per GVSP packet; 0 = negotiated
  std::int64_t packet_delay_ns = 0;      // GigE inter-packet delay; 0 = none
  std::int64_t socket_buffer_bytes = 0;  // GigE receive buffer; 0 = Aravis's (one payload)
  int buffers = 8;                       // the stream's preallocated buffer pool
  bool stamp_at_exposure_end = false;    // the camera stamps the end, not the start
  // No frame for timeout_ms is a fault (0: one deadline, 3 frame periods at rate_hz);
  // still none after stall_reconnect_ms and the camera is reopened, first after
  // reconnect_initial_ms, doubling up to reconnect_max_ms.
  double timeout_ms = 0.0;
  double stall_reconnect_ms = 500.0;
  double reconnect_initial_ms = 100.0;
  double reconnect_max_ms = 2000.0;
};

// Throws common::ConfigError naming file, line and key.
AravisSettings parse_aravis_settings(const common::ConfigMap& m);

}  // namespace tweezers::frame_grabber
