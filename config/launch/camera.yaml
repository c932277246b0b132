# The real cell with a GigE Vision camera: the frame grabber on Aravis
# (services/frame_grabber_gige.yaml), the tracker, the servo and the hardware bridge on
# one host. On the three-machine cell the camera PC runs hosts/camera_pc_gige.yaml.
# The camera's rate sets every node's deadlines (camera_rate_hz): keep it equal to the
# grabber's rate_hz.
#   tweezers-frame-grabber --list
#   tweezers-launch config/launch/camera.yaml --domain 3
domain: 0
qos: ../qos/tweezers.xml
camera_rate_hz: 500
grace_period_s: 3
startup_s: 1
processes:
  - name: monitor
    executable: tweezers-monitor
    config: ../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  - name: hw-bridge
    executable: tweezers-hw-bridge
    config: ../services/hw_bridge.yaml
    required: true
  # The grabber reconnects to a lost camera itself (grabber.camera_fault on
  # system/diagnostics meanwhile), so a restart is for a crash only.
  - name: frame-grabber
    executable: tweezers-frame-grabber
    rt_priority: 90
    config: ../services/frame_grabber_gige.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80
    config: ../services/tracker.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
  - name: servo
    executable: tweezers-servo
    rt_priority: 85
    config: ../services/servo.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
