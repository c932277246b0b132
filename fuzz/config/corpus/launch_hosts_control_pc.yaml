# Control PC of a three-machine cell: the visual servo and the monitor.
#   tweezers-launch config/launch/hosts/control_pc.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
processes:
  - name: servo
    executable: tweezers-servo
    config: ../../services/servo.yaml
    required: true
  - name: monitor
    executable: tweezers-monitor
    config: ../../services/monitor.yaml
    restart: on-failure
    max_restarts: 10
