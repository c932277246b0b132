# Control PC of a three-machine cell: the visual servo (the monitor is on the camera PC,
# with the frames it reads). On a network without multicast, the Discovery Server
# runs here too (tweezers-discovery@.service, or the process below uncommented).
#   tweezers-launch config/launch/hosts/control_pc.yaml --domain 0
domain: 0
qos: ../../qos/tweezers.xml
grace_period_s: 3
processes:
  # - name: discovery
  #   executable: /usr/bin/fast-discovery-server
  #   args: ["-i", "0", "-l", "192.168.10.2", "-p", "11811"]
  #   dds: false
  #   required: true  # its clients (every host) find each other only through it
  - name: servo
    executable: tweezers-servo
    rt_priority: 85  # SCHED_FIFO, as its systemd unit
    config: ../../services/servo.yaml
    required: true
