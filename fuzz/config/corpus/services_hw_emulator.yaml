# tweezers-hw-emulator: an emulated actuator controller (hw/PROTOCOL.md).
bind: 127.0.0.1
port: 47010                  # UDP; the bridge's controller.port
urdf: ../robot/hand.urdf     # joint order, position and velocity limits (relative to this file)
tweezers: ../robot/tweezers.yaml  # tweezers spring: tip gap for the squeeze applied
command_timeout_ms: 20       # the controller's own watchdog: hold when commands stop
grip_speed: 0.15             # tip gap change rate [m/s]
faults:                      # misbehaviour for tests (command-line flags override)
  drop_fraction: 0.0         # fraction of replies not sent
  delay_us: 0                # every reply this late
  silent_after: 0            # stop replying after N replies (0 = never)
  seed: 1
