# Camera PC of a three-machine cell with a GigE Vision camera on its own NIC (jumbo
# frames, docs/deployment.md "GigE Vision cameras"): the frame grabber on Aravis, the
# tracker and the monitor, as hosts/camera_pc.yaml with the camera's configuration.
#   tweezers-frame-grabber --list
#   tweezers-launch config/launch/hosts/camera_pc_gige.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
camera_rate_hz: 500
grace_period_s: 3
processes:
  - name: frame_grabber
    executable: tweezers-frame-grabber
    rt_priority: 90
    cpus: [2]  # away from the camera NIC's interrupts (docs/deployment.md)
    config: ../../services/frame_grabber_gige.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80
    cpus: [3]
    config: ../../services/tracker.yaml
    restart: on-failure
    max_restarts: 10
    restart_backoff_s: 0.2
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 10
