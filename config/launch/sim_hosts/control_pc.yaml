# The simulated cell split over hosts, control PC: the visual servo, which gets features
# and joint state from the camera PC and sends commands back to the sim standing in for
# the hand (camera_pc.yaml).
#   tweezers-launch config/launch/sim_hosts/control_pc.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
startup_s: 1
camera_rate_hz: 500  # as sim.yaml; lockstep runs pass --camera-rate 0
processes:
  - name: servo
    executable: tweezers-servo
    rt_priority: 85  # SCHED_FIFO, as its systemd unit
    config: ../../services/servo.yaml
    restart: on-failure
    max_restarts: 3
    restart_backoff_s: 0.2
