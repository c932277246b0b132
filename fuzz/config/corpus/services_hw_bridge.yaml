# tweezers-hw-bridge: hand/joint_command -> UDP actuator controller -> hand/joint_state.
urdf: ../robot/hand.urdf     # joint order, position and velocity limits, model_hash
controller:                  # where the actuator controller listens (hw/PROTOCOL.md)
  host: 127.0.0.1
  port: 47010
  watchdog_ms: 20            # its own command timeout (hw_emulator.yaml's command_timeout_ms)
local:                       # the bridge's own UDP socket (port 0 = any free port)
  host: 127.0.0.1
  port: 0
rate_hz: 1000                # control rate: one command datagram per period
grip_force_max: 12.0         # [N] the fingers' maximum output (paper, Sec. IV-A)
acceleration:                # the URDF has no acceleration limits: [rad/s^2], slider [m/s^2]
  default: 2000.0            # 300 rpm reached in ~16 ms
  slider: 40.0
safety:
  max_command_age_ms: 20     # commands stamped (command_pub_ns) longer ago are ignored; <= controller.watchdog_ms
  future_tolerance_ms: 5     # stamps this far in the future are ignored (clock error)
  command_deadline_ms: 10    # no fresh command for this long: hold (zero velocity); <= max_command_age_ms
  reply_timeout_ms: 20       # no valid state for this long: controller fault
  retry_initial_ms: 10       # probing a silent controller: first interval,
  retry_max_ms: 500          #   doubling up to this
  velocity_reject_factor: 2.0  # |qdot_d| above this times the limit is rejected, not clamped
  position_reject_margin: 0.1  # q_d beyond a limit by more than this is rejected
  auto_activate: true        # configured -> active once the controller answers
realtime:                    # the control loop's thread (warns and carries on if not permitted)
  fifo_priority: 0           # SCHED_FIFO 1..99 on a real cell; 0 = normal scheduling
  cpu: -1                    # pin to this CPU; -1 = no pinning
  lock_memory: false         # mlockall
