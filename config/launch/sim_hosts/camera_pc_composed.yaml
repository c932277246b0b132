# The simulated cell's camera PC as camera_pc.yaml, with the sim and the tracker in one
# process (tweezers-container; docs/design/composition.md): each frame reaches the
# tracker by Fast DDS's intra-process delivery, in the sim's writing thread. The monitor
# stays apart, reading the same topics; features and joint state leave the host as
# before; commands come in from the control PC.
#   tweezers-launch config/launch/sim_hosts/camera_pc_composed.yaml --domain 0
# (servo on the control PC: control_pc.yaml; trials from any host: tweezers-trials --attach)
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
startup_s: 1
camera_rate_hz: 500  # as sim.yaml; lockstep runs pass --camera-rate 0
# One process to the launcher, where the sim stood; required, as the sim is. Each node's
# rt_priority is that of its thread (and of the threads it starts).
composed:
  - name: camera
    nodes: [sim, tracker]
processes:
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 3
  - name: sim
    executable: tweezers-sim
    rt_priority: 90  # its thread's SCHED_FIFO, as the frame grabber's unit
    config: ../../services/sim.yaml
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # its thread's SCHED_FIFO, as its systemd unit
    config: ../../services/tracker.yaml
