# tweezers-frame-grabber on a GigE Vision camera through Aravis (services/frame_grabber/
# README.md "GigE Vision and USB3 Vision cameras"). Every feature below is checked against
# the camera's own range when it is opened, and refused naming feature, value and range.
#   tweezers-frame-grabber --list                 # the camera ids Aravis finds
#   tweezers-frame-grabber --config config/services/frame_grabber_gige.yaml
source:
  type: aravis
  location: any          # a camera id from --list (e.g. Basler-21234567), an IP, or any
roi:                     # the sensor ROI on the camera (OffsetX, OffsetY, Width, Height)
  x: 0
  y: 0
  width: 1280
  height: 1024
rate_hz: 500             # AcquisitionFrameRate (free running); camera/frame's deadline is 3 periods
exposure_us: 1000        # ExposureTime (ExposureAuto off); 0 leaves the camera's
aravis:
  pixel_format: Mono8    # Mono8; Mono10/12/16 are shifted to 8 bit; others refused
  trigger_mode: "Off"    # On: frames on TriggerSource (quoted: YAML reads Off as false)
  # trigger_source: Line1
  packet_size: 8192      # GevSCPSPacketSize, bytes: jumbo frames (MTU 9000) on the camera NIC;
                         # 0 negotiates the largest that passes (docs/deployment.md)
  packet_delay_ns: 0     # GevSCPD: raise it when several cameras share a link
  socket_buffer_bytes: 0 # 0: one payload (net.core.rmem_max must allow it)
  buffers: 16            # the stream's buffer pool, allocated once
  timestamp_at: exposure_start  # what the camera's timestamp marks (vendor manual)
  timeout_ms: 0          # no frame for this long is a fault; 0 = one deadline
  stall_reconnect_ms: 500
  reconnect_initial_ms: 100
  reconnect_max_ms: 2000
