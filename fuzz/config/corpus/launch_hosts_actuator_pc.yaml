# Actuator side of a three-machine cell: the bridge to the actuator controller.
#   tweezers-launch config/launch/hosts/actuator_pc.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
processes:
  - name: hw_bridge
    executable: tweezers-hw-bridge
    config: ../../services/hw_bridge.yaml
    required: true
