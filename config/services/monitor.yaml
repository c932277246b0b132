# tweezers-monitor (services/monitor/README.md).
# Deadlines derive from the nominal rates as in every node (runtime/deadlines.hpp):
# deadline = deadline_factor / rate on camera/frame, vision/features, hand/joint_command
# (camera rate) and hand/joint_state (state rate). DDS matches a writer only if it offers
# a deadline no longer than the monitor requests, so these must be the deployment's:
# --camera-rate or $TWEEZERS_CAMERA_RATE_HZ (set by tweezers-launch) override camera_rate_hz.
camera_rate_hz: 1000  # 0: no deadlines (lockstep simulation)
state_rate_hz: 1000
deadline_factor: 3
report_period_s: 1.0
reader_depth: 32      # samples queued per topic for the monitor, so bursts are not lost to it
# One thread per CPU at this SCHED_FIFO priority wakes every period_ms; a wake-up later
# than threshold_us is the machine not running that CPU, and a deadline miss such a stall
# covers is flagged machine_stall (services/monitor/stall_witness.hpp). 0: no witness.
# A shorter period sees more of each stall and costs more wake-ups (bench/README.md: CPU
# per frame); a stall is seen from the first wake-up it delays, so up to a period is not.
stall_witness:
  priority: 99
  period_ms: 2
  threshold_us: 500
outputs:
  json_out: ""        # JSON lines file (--json-out); "" = none
  metrics_port: 0     # HTTP port: dashboard at /, Prometheus at /metrics (--http-port); 0 = off
  metrics_bind: 127.0.0.1
  live: auto          # live table: auto (when stdout is a terminal), on, off
