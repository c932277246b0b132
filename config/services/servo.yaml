# tweezers-servo: resolved-rate IBVS and the grasp strategies (services/servo/README.md).
# Every key is required; unknown keys are refused. Paths are relative to this file.
frame_rate_hz: 500            # camera rate: one command per frame; deadlines derive from it

model:
  urdf: ../robot/hand.urdf
  camera: ../camera/camera.yaml
  tool: ../robot/tweezers.yaml
  tip_link: tweezers_tip
  tool_link: tweezers

law:
  gain: 45.0                  # k of Eq. 8 [1/s]: the image error decays as exp(-k t)
  feedforward: true           # add the target's image velocity (xidot_d)

# Joints that move the tip in the image plane. The wrist roll and the thumb rotations
# move it mostly along y (the camera's depth), the index and the right thumb not at all:
# they are held. The right thumb's squeeze is the grip force (JointCommand.grip_force).
task_joints: [slider, wrist_pitch, thumb_left_flex1, thumb_left_flex2]
# The grip posture the null-space term pulls the task joints back to [m, rad].
posture:
  slider: 0.0
  wrist_pitch: 0.0
  thumb_left_flex1: 0.0
  thumb_left_flex2: 0.0

pseudo_inverse:
  # Singular values of J W are in px/s (J in px per joint unit, W the speed limits).
  epsilon_px_s: 500.0         # damping starts below this
  lambda_max_px_s: 2000.0     # damping at a singularity

null_space:
  posture_gain: 5.0           # [1/s]
  limit_gain: 50.0            # [1/s] inside the margin
  limit_margin: 0.1           # fraction of each joint's range

limits:
  speed_fraction: 0.9         # of the URDF velocity limits
  accel_time_s: 0.02          # 0 to full speed in 20 ms (the hand: 180 deg in 0.1 s)
  # The hand can accelerate far harder than the grip holds the tweezers: at 20 ms to full
  # speed the wrist alone turns them at ~1400 rad/s^2, ~35 N mm at the passive joint
  # against ~5 N mm of rotational friction. Each command's change is scaled so the
  # moment it causes (model::passive_joint_load) stays within this share of mu_rs F_n
  # at the commanded grip; the rest covers the actuators' lag and the neglected terms.
  # The sim's first-order actuators (3 ms) reach ~1.4x the mean acceleration right after
  # each 2 ms command step: a larger share lets the passive joint slip in many approach
  # frames, a smaller one slows the approach (fewer grasps); 0.65 keeps slips rare.
  grip_moment_fraction: 0.65

freshness:                    # each at most 5 frame periods (refused at start-up)
  max_feature_age_ms: 6.0     # exposure to now: 3 frame periods
  max_joint_age_ms: 5.0

strategy:
  mode: auto                  # auto | plane | upward | downward
  detect_frames: 3            # valid target frames the image speed is measured over
  vertical_speed_px_s: 600.0  # |mean dv| above this is flight (0.25 m/s at 0.5 m)
  phase2_speed_px_s: 1200.0   # upward: phase I -> II once the grain is slower (0.5 m/s)
  # A grain slower than vertical_speed_px_s is the plane case only on the table's row (its
  # centre one radius above z = 0, by the camera model at the tips' depth). This far
  # above that it is hanging in the air at rest, i.e. just released: the downward case
  # (0 turns this off). 1 cm is ~47 px, well above the row's noise.
  table_clearance_m: 0.01

plane:                        # Eq. 10: k -> k + a (b - |dxi/dx|)
  a: 0.01                     # [1/s per px/m]
  b_px_per_m: 4740.0          # nominal |dxi/dx|: fx / depth = 2370 / 0.5
  k_min: 10.0
  k_max: 60.0
  min_motion_m: 0.0005        # tip motion between estimates (noise floor)
  smoothing: 0.3
  # The grip lightens from the air grip to the plane's (point contact) once the tip,
  # by the kinematics with the measured passive angle, is this low over the table.
  touch_height_m: 0.004
  # Touchdown (Sec. III-A, Fig. 9: the tips touch the table, then move along it): the
  # tip point is aimed touch_depth_m into the table and the jaw line below_centre_m under
  # the grain's centre (its radius, downward.grain_diameter_m / 2, over the table), i.e.
  # the grain is aimed at the jaws (radius + depth - below) / sin(jaw slope) behind the
  # tip, at most jaw_reach_m (the sim's 12 mm capture length, less a margin). Off: the
  # tip point aims at the grain's centre and stays ~5 mm over the table. Off because this
  # hand reaches the table only at the edge of its workspace: the tips descend by
  # pitching the tweezers, near the table they are ~70 deg steep, where lowering the tip
  # is singular, and they stall 0.5-1 mm above it (docs/known-limits.md).
  touchdown: false
  touch_depth_m: 0.0002       # the table's give under the 0.3 N touch (grip.touch_force_n)
  below_centre_m: 0.0015      # half the sim's 3 mm (0.6 radii) holding tolerance
  jaw_reach_m: 0.011

downward:
  # Planned intercept (services/servo/intercept.hpp): the grain's fall is predicted with
  # gravity in the image (camera model), the tips wait and then accelerate down so they
  # reach the meeting row at the grain's predicted speed. The meeting row is this far
  # above the image's bottom edge (80 px: ~1.7 cm, the grain's 24 px radius and a margin
  # kept in view). 0 turns the plan off and uses the exponential law below.
  meet_margin_px: 80.0
  # The tip's downward acceleration and top speed the plan counts on, and how far the tips
  # first rise (a longer way down, at a shallower tweezers pitch where pitching moves the
  # tip more vertically). Tuned in the in-process loop (tests/servo/servo_sim_lab) for the
  # lowest grain-to-tips speed at the meeting (the capture needs <= 0.3 m/s): for the 6 cm
  # drop (downward.yaml) with the close ahead below, 22 m/s^2 and 100 px sit in the middle
  # of the plateau where every lab trial is caught, and without the rise none is
  # (docs/design/downward-intercept.md).
  tip_accel_m_s2: 22.0
  tip_speed_m_s: 2.0
  rise_px: 100.0
  # Closing ahead of the meeting: the arms touch the grain once the squeeze has closed the
  # tip gap to the grain's diameter, (squeeze_for_opening(d) - air grip) / squeeze rate
  # after "close" (~5 ms from the 6.65 N air grip: 7 N preload + 250 N/m * 5 mm = 8.25 N at
  # 300 N/s), plus the frame the command takes to apply. The servo closes when the tip is
  # predicted on the grain and slow relative to it that much later, not when it is now.
  squeeze_rate_n_s: 300.0     # the thumbs' squeeze rate (sim.yaml's; the hand's spec)
  grain_diameter_m: 0.010     # paper Sec. IV-B: 5 mm radius
  # The grain is aimed this far behind the tip point along the jaws: the capture zone runs
  # from the tip point back, and the grain still gains on the tips a little as they close
  # (lab, forced downward, seeds 1-30: 0 mm 23/30, 1-2 mm 29/30, 3 mm 12/30, dropped).
  jaw_point_m: 0.002
  # Closes when the tip is predicted this near the grain at the touch (~2.5 mm: the jaws
  # hold within 3 mm of their line; 6 px, the grasp's own, closed too late: 0-3/20).
  close_within_px: 12.0
  # Exponential law (Eq. 8 with k = ln(e0 / tol) / T, the slowest gain that still closes).
  closing_time_s: 0.03        # kept at the end of the budget for the tips to close
  k_min: 10.0
  k_max: 80.0

grasp:
  timeout_s: 0.2              # paper Sec. IV-C: grasp within 200 ms of first sight
  lost_s: 0.01                # target invisible this long: failed
  on_target_px: 6.0           # close when the tip is this near the grain ...
  # ... and this slow relative to it: 700 px/s is 0.15 m/s at the tips' depth, slow
  # enough for the closing arms not to knock the grain away [assumption], and above the
  # noise of the difference of two tracker velocities (~200 px/s), below which the servo
  # hovers on the grain without closing (docs/design/grasp-tuning.md).
  relative_speed_px_s: 700.0
  close_time_s: 0.05
  settle_speed_m_s: 0.02      # tip gap speed under which the tips have closed
  min_hold_gap_m: 0.005       # a closed gap under this held nothing (grain is 10 mm)
  verify_time_s: 0.02
  hold_px: 12.0               # image error allowed while verifying the hold

grip:                         # loads the per-phase grip forces are computed for
  # The tweezers' preload (4 N, config/robot/tweezers.yaml) caps the in-air grip: above
  # about 8 m/s^2 (worst direction, on top of gravity) soft-finger contact would need a
  # squeeze that already closes the tips, so the air cases plan for 5 m/s^2.
  air_accel_m_s2: 5.0         # largest grip acceleration in the air cases
  plane_accel_m_s2: 1.0       # approaching the table
  touch_force_n: 0.3          # table reaction at the tip at touchdown
  margin: 0.05                # kept from each end of a force window

contact:
  angle_tol_rad: 0.02         # passive-joint turn that means point contact
