# Camera PC of a three-machine cell: the camera, the image processing and the monitor.
# The monitor reads camera/frame; here it takes each frame by loan, on another host
# every frame (1.3 MB, 500 Hz: 5 Gbit/s) would cross the cell network for it.
#   tweezers-launch config/launch/hosts/camera_pc.yaml --domain 0
# (docs/deployment.md: all three hosts, discovery, clocks)
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
processes:
  - name: frame_grabber
    executable: tweezers-frame-grabber
    rt_priority: 90  # SCHED_FIFO, as its systemd unit
    config: ../../services/frame_grabber.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # SCHED_FIFO, as its systemd unit
    config: ../../services/tracker.yaml
    restart: on-failure
    max_restarts: 10
    restart_backoff_s: 0.2
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 10
