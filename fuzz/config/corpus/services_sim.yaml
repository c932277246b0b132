# tweezers-sim (sim/node). Relative paths are relative to this file.
robot_urdf: ../robot/hand.urdf
camera_yaml: ../camera/camera.yaml
tweezers_yaml: ../robot/tweezers.yaml
scenario_dir: ../scenarios
mode: lockstep               # lockstep (deterministic) | realtime (wall-clock frames)
lockstep_timeout_ms: 500     # no command for a frame this long: a miss, previous command held (long: a miss breaks a seed's repeatability, and in lockstep only slowness causes one)
servo_ready_timeout_ms: 500  # wait this long for servo/status with the new trial_id
world:
  substep_s: 0.0001               # 0.1 ms physics step; 20 per frame at 500 fps
  actuator_time_constant_s: 0.003 # first-order joint response (assumption; 180 deg / 0.1 s hand)
  revolute_inertia: 0.0002        # reflected inertia of a hand joint [kg m^2] (assumption)
  slider_mass: 2.5                # hand + carriage on the slider [kg] (assumption)
  position_gain: 50.0             # COMMAND_POSITION: qdot = k (q_d - q) [1/s]
  initial_grip_force: 6.0         # soft-finger under gravity (needs ~2.3 N), below the 7 N preload: tips open
  # Thumbs' squeeze rate [N/s]: the fingers' full 12 N output in 40 ms (they close 180 deg
  # in 0.1 s, Sec. IV-A) [assumption]; the 3.75 N of spring travel closes the tips in
  # ~13 ms, and the plane's air-to-point grip change (~4 N) fits between frames of the
  # descent. A rate much lower would take longer to close than the servo's 50 ms.
  squeeze_rate: 300.0
  table_stiffness: 3000.0         # tip-table penalty contact [N/m]
  table_damping: 4.0              # ~critical for the tweezers swinging on the table [N s/m]
  tip_table_friction: 0.3         # steel tip on the table
  flip_speed: 0.3                 # grain-to-tips speed at touch above which it is knocked away [m/s]
  capture_length: 0.012           # jaw length behind the tip point that holds the grain [m]
  capture_offset: 0.6             # grain centre within 0.6 radii of the jaw line to be held
  jaw_half_height: 0.0025         # the arms are 5 mm tall in hand.urdf
  passive_limit: 1.0              # |grip_angle| stop, as hand.urdf's tweezers_grip limit [rad]
  grain_friction: 0.5             # plastic grain on the steel tips
  lost_after_s: 0.02              # out of view this long after being seen: missed
