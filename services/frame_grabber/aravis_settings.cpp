#include "services/frame_grabber/aravis_settings.hpp"

#include <stdexcept>

#include "services/frame_grabber/genicam_checks.hpp"

namespace tweezers::frame_grabber {

using common::Bounds;

AravisSettings parse_aravis_settings(const common::ConfigMap& m) {
  AravisSettings s;
  s.pixel_format = m.string_or("pixel_format", s.pixel_format);
  try {
    pixel_depth(s.pixel_format);
  } catch (const std::invalid_argument& e) {
    m.fail("pixel_format", e.what());
  }
  s.trigger_mode = m.choice_or("trigger_mode", s.trigger_mode, {"Off", "On"});
  s.trigger_source = m.string_or("trigger_source", "");
  if (s.trigger_mode == "On" && s.trigger_source.empty())
    m.fail("trigger_source",
           "must name the trigger (e.g. Line1, Software) when trigger_mode is On");
  s.packet_size = m.integer_or("packet_size", 0, Bounds{.min = 0, .max = 65535});
  s.packet_delay_ns = m.integer_or("packet_delay_ns", 0, Bounds{.min = 0, .max = 1e9});
  s.socket_buffer_bytes = m.integer_or("socket_buffer_bytes", 0, Bounds{.min = 0, .max = 1 << 30});
  s.buffers = static_cast<int>(m.integer_or("buffers", s.buffers, Bounds{.min = 2, .max = 256}));
  s.stamp_at_exposure_end = m.choice_or("timestamp_at", "exposure_start",
                                        {"exposure_start", "exposure_end"}) == "exposure_end";
  s.timeout_ms = m.number_or("timeout_ms", s.timeout_ms, Bounds{.min = 0.0, .max = 60000.0});
  s.stall_reconnect_ms =
      m.number_or("stall_reconnect_ms", s.stall_reconnect_ms, Bounds{.min = 1.0, .max = 600000.0});
  s.reconnect_initial_ms = m.number_or("reconnect_initial_ms", s.reconnect_initial_ms,
                                       Bounds{.min = 1.0, .max = 600000.0});
  s.reconnect_max_ms =
      m.number_or("reconnect_max_ms", s.reconnect_max_ms, Bounds{.min = 1.0, .max = 600000.0});
  if (s.reconnect_max_ms < s.reconnect_initial_ms)
    m.fail("reconnect_max_ms", "must not be below reconnect_initial_ms");
  return s;
}

}  // namespace tweezers::frame_grabber
