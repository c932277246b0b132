# tweezers-monitor (services/monitor/README.md).
# Deadlines derive from the nominal rates: deadline = deadline_factor / rate. A writer
# must offer a deadline no longer than the monitor's, or DDS will not match them (the
# monitor warns).
camera_rate_hz: 500
state_rate_hz: 1000
deadline_factor: 2
report_period_s: 1.0
reader_depth: 32      # samples queued per topic for the monitor, so bursts are not lost to it
deadlines:            # which rate each topic's deadline derives from: camera, state or none
  camera/frame: camera
  vision/features: camera
  hand/joint_command: camera
  hand/joint_state: state
  servo/status: camera
  sim/ground_truth: camera
  system/diagnostics: none
outputs:
  json_out: ""        # JSON lines file (--json-out); "" = none
  metrics_port: 0     # Prometheus /metrics port (--metrics-port); 0 = off
  metrics_bind: 127.0.0.1
  live: auto          # live table: auto (when stdout is a terminal), on, off
