# The simulated cell split over hosts, camera PC: the sim stands in for the camera and the
# hand, so the frames stay on this host as they do on the real cell (a 1280x1024 frame is
# 1.3 MB; at 500 Hz, 5 Gbit/s on the cell network), and the monitor is here too because
# it reads camera/frame. Features and joint state leave the host; commands come in.
#   tweezers-launch config/launch/sim_hosts/camera_pc.yaml --domain 0
# (servo on the control PC: control_pc.yaml; trials from any host: tweezers-trials --attach)
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
startup_s: 1
camera_rate_hz: 500  # as sim.yaml; lockstep runs pass --camera-rate 0
processes:
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  - name: sim
    executable: tweezers-sim
    rt_priority: 90  # SCHED_FIFO, as the frame grabber's unit (the sim is the camera here)
    config: ../../services/sim.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # SCHED_FIFO, as its systemd unit
    config: ../../services/tracker.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
