# Camera PC of a three-machine cell as camera_pc.yaml, with the frame grabber and the
# tracker in one process (tweezers-container; docs/design/composition.md): each frame
# reaches the tracker by Fast DDS's intra-process delivery, in the grabber's writing
# thread, with no wake-up of another process. The monitor stays apart and reads the same
# camera/frame by loan; features leave the host as before.
#   tweezers-launch config/launch/hosts/camera_pc_composed.yaml --domain 0
# (docs/deployment.md: all three hosts, discovery, clocks)
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
# One process to the launcher: a crashed tracker restarts the grabber with it (the camera
# reconnects), which the separate processes of camera_pc.yaml avoid; required, as the
# frame grabber is. Each node's rt_priority is that of its thread.
composed:
  - name: camera
    nodes: [frame_grabber, tracker]
    restart: on-failure
    max_restarts: 10
    restart_backoff_s: 0.2
processes:
  - name: frame_grabber
    executable: tweezers-frame-grabber
    rt_priority: 90  # its thread's SCHED_FIFO, as its systemd unit
    config: ../../services/frame_grabber.yaml
    # args: ["--frame-data-sharing", "off"] hands the composed tracker each frame without
    # a copy; the monitor here then copies it out of shared memory instead (measured in
    # docs/design/composition.md).
    required: true
  - name: tracker
    executable: tweezers-tracker
    rt_priority: 80  # its thread's SCHED_FIFO, as its systemd unit
    config: ../../services/tracker.yaml
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 10
