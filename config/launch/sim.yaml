# The simulated cell: the simulator stands in for the camera, the frame grabber, the
# hardware bridge and the hand (DESIGN.md section 2); tracker and servo are the same
# binaries as on the real cell. Paths are relative to this file.
#   tweezers-launch config/launch/sim.yaml --domain 12 --set sim.arg=--realtime
domain: 0
qos: ../qos/tweezers.xml
# camera_rate_hz: every node's deadlines ($TWEEZERS_CAMERA_RATE_HZ; 0 = none, as in
# lockstep). Left unset, every node uses the runtime's default (1000 Hz); set it only
# once every node derives its deadlines from it (tracker.yaml's frame_deadline_ms is
# fixed at 5 ms, which a 500 Hz sim's 6 ms offer would not match).
grace_period_s: 3
startup_s: 1
camera_rate_hz: 500  # the scenarios' 500 fps (paper Sec. IV-A); topic deadlines derive from it
# rt_priority: the pipeline's processes run SCHED_FIFO (all their threads, Fast DDS's
# receive threads included), so on a busy machine a frame's hop is not queued behind
# other work; the monitor stays on normal scheduling. Where it is not permitted the
# launcher warns and they run normally: --set NAME.rt_priority=0 turns it off.
processes:
  # First, so it sees the first samples of every topic.
  - name: monitor
    executable: tweezers-monitor
    config: ../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  - name: sim
    executable: tweezers-sim
    rt_priority: 90  # SCHED_FIFO, as the frame grabber's unit (the sim is the camera here)
    config: ../services/sim.yaml
    required: true  # without the world there is nothing to run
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
