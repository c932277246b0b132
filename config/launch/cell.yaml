# The real cell: camera through the frame grabber, the actuator controller through the
# hardware bridge (DESIGN.md section 2). On several hosts, run one launch file per host
# with the processes of that host enabled (--set NAME.enabled=false for the others),
# or the layouts in hosts/; what the stamps mean across hosts: docs/deployment.md.
#   tweezers-launch config/launch/cell.yaml --domain 3
domain: 0
qos: ../qos/tweezers.xml
# camera_rate_hz: every node's deadlines ($TWEEZERS_CAMERA_RATE_HZ; 0 = none, as in
# lockstep). Left unset, every node uses the runtime's default (1000 Hz); set it only
# once every node derives its deadlines from it (tracker.yaml's frame_deadline_ms is
# fixed at 5 ms, which a 500 Hz sim's 6 ms offer would not match).
grace_period_s: 3
startup_s: 1
processes:
  - name: monitor
    executable: tweezers-monitor
    config: ../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  # The bridge first: it holds the hand safe until commands arrive, and a crash must
  # not go unnoticed, so it is required rather than restarted.
  - name: hw-bridge
    executable: tweezers-hw-bridge
    config: ../services/hw_bridge.yaml
    required: true
  - name: frame-grabber
    executable: tweezers-frame-grabber
    rt_priority: 90  # SCHED_FIFO, as its systemd unit
    config: ../services/frame_grabber.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # SCHED_FIFO, as its systemd unit
    config: ../services/tracker.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
  - name: servo
    executable: tweezers-servo
    rt_priority: 85  # SCHED_FIFO, as its systemd unit
    config: ../services/servo.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
