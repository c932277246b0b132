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

freshness:
  max_feature_age_ms: 6.0     # exposure to now: 3 frame periods
  max_joint_age_ms: 5.0

strategy:
  mode: auto                  # auto | plane | upward | downward
  detect_frames: 3            # valid target frames the image speed is measured over
  vertical_speed_px_s: 600.0  # |mean dv| above this is flight (0.25 m/s at 0.5 m)
  phase2_speed_px_s: 1200.0   # upward: phase I -> II once the grain is slower (0.5 m/s)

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
  touchdown: false
  touch_depth_m: 0.0002
  below_centre_m: 0.0015
  jaw_reach_m: 0.011

downward:
  closing_time_s: 0.03        # kept at the end of the budget for the tips to close
  k_min: 10.0
  k_max: 80.0

grasp:
  timeout_s: 0.2              # paper Sec. IV-C: grasp within 200 ms of first sight
  lost_s: 0.01                # target invisible this long: failed
  on_target_px: 6.0           # close when the tip is this near the grain ...
  # ... and this slow relative to it: 700 px/s is 0.15 m/s at the tips' depth, slow
  # enough for the closing arms not to knock the grain away [assumption], and above the
  # noise of the difference of two tracker velocities (~200 px/s): at 400 px/s the
  # servo hovered on the grain without closing in 2 of 10 plane trials.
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
