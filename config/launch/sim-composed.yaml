# The simulated cell with the sim, the tracker and the servo in one process
# (tweezers-container; docs/design/composition.md): a frame, its features and its
# command pass between them by Fast DDS's intra-process delivery, with no other process
# woken, and stay on the domain for the monitor, the recorder and other hosts. The
# monitor runs apart. Otherwise as sim.yaml; paths are relative to this file.
#   tweezers-launch config/launch/sim-composed.yaml --domain 12 --set sim.arg=--realtime
#   tweezers-trials --launch config/launch/sim-composed.yaml --trials 20
domain: 0
qos: ../qos/tweezers.xml
grace_period_s: 3
startup_s: 1
camera_rate_hz: 500  # the scenarios' 500 fps (paper Sec. IV-A); topic deadlines derive from it
# One process to the launcher: it starts where the sim stood, after the monitor; a
# required node (the sim) makes it required. Each node's rt_priority and cpus are those
# of its thread (and of the threads it starts); restart and start keys belong to the
# group. enabled: false runs the three as separate processes, as sim.yaml does.
composed:
  - name: pipeline
    nodes: [sim, tracker, servo]
    restart: never
processes:
  # First, so it sees the first samples of every topic.
  - name: monitor
    executable: tweezers-monitor
    config: ../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  - name: sim
    executable: tweezers-sim
    rt_priority: 90  # its thread's SCHED_FIFO, as the frame grabber's unit
    config: ../services/sim.yaml
    required: true  # without the world there is nothing to run
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # its thread's SCHED_FIFO, as its systemd unit
    config: ../services/tracker.yaml
  - name: servo
    executable: tweezers-servo
    rt_priority: 85  # its thread's SCHED_FIFO, as its systemd unit
    config: ../services/servo.yaml
