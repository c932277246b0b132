# The servo's belief against the world, as on a real cell: each axis perturbs one side
# only (belief.* is what the servo assumes, world.* / scenario.* / sim.* what the sim
# simulates), swept outwards until success falls to the paper's 40%.
#   tweezers-study run config/studies/robustness.yaml --trials 100
# Not expressible yet (no such key on the world side): a spread of the grain's radius
# and density within a scenario (the axes below offset them instead) and lighting
# (only the exposure changes).
name: robustness
description: belief against world, one axis at a time
scenarios: [plane_slide, upward, downward]
trials: 20
seed: 4711
baseline: shipped
variants:
  - name: shipped
sweeps:
  # Camera calibration error: the servo's camera model against the sim's.
  - axis: focal_error_pct
    unit: "% of fx, fy"
    nominal: 0
    keys: [belief.camera.fx, belief.camera.fy]
    values: [1896.0, 2133.0, 2251.5, 2488.5, 2607.0, 2844.0]
    x: [-20, -10, -5, 5, 10, 20]
  - axis: principal_u_error_px
    unit: px
    nominal: 0
    keys: [belief.camera.cx]
    values: [559.5, 599.5, 619.5, 659.5, 679.5, 719.5]
    x: [-80, -40, -20, 20, 40, 80]
  - axis: principal_v_error_px
    unit: px
    nominal: 0
    keys: [belief.camera.cy]
    values: [431.5, 471.5, 491.5, 531.5, 551.5, 591.5]
    x: [-80, -40, -20, 20, 40, 80]
  - axis: pose_roll_error_deg
    unit: deg
    nominal: 0
    keys: [belief.camera.rpy_deg]
    values: [[-94.0, 0.0, 0.0], [-92.0, 0.0, 0.0], [-91.0, 0.0, 0.0], [-89.0, 0.0, 0.0], [-88.0, 0.0, 0.0], [-86.0, 0.0, 0.0]]
    x: [-4, -2, -1, 1, 2, 4]
  - axis: pose_yaw_error_deg
    unit: deg
    nominal: 0
    keys: [belief.camera.rpy_deg]
    values: [[-90.0, 0.0, -4.0], [-90.0, 0.0, -2.0], [-90.0, 0.0, -1.0], [-90.0, 0.0, 1.0], [-90.0, 0.0, 2.0], [-90.0, 0.0, 4.0]]
    x: [-4, -2, -1, 1, 2, 4]
  - axis: pose_x_error_mm
    unit: mm
    nominal: 0
    keys: [belief.camera.position]
    values: [[0.04, -0.5, 0.09], [0.05, -0.5, 0.09], [0.055, -0.5, 0.09], [0.065, -0.5, 0.09], [0.07, -0.5, 0.09], [0.08, -0.5, 0.09]]
    x: [-20, -10, -5, 5, 10, 20]
  - axis: pose_depth_error_mm
    unit: mm
    nominal: 0
    keys: [belief.camera.position]
    values: [[0.06, -0.52, 0.09], [0.06, -0.51, 0.09], [0.06, -0.505, 0.09], [0.06, -0.495, 0.09], [0.06, -0.49, 0.09], [0.06, -0.48, 0.09]]
    x: [-20, -10, -5, 5, 10, 20]
  # Contact: the world's fingers against the servo's tweezers.yaml (friction 0.8/0.6,
  # Shore A 30).
  - axis: friction_scale
    unit: "x the servo's mu"
    nominal: 1.0
    keys: [scenario.fingers.friction_scale]
    values: [[0.36, 0.44], [0.54, 0.66], [0.63, 0.77], [1.17, 1.43], [1.35, 1.65]]
    x: [0.4, 0.6, 0.7, 1.3, 1.5]
  # The shipped scenarios differ (plane 30, upward and downward 50) while the servo
  # assumes 30 in all: this axis sets every scenario's world to the value, so it has no
  # single nominal point (the baseline is not drawn on it).
  - axis: hardness_shore_a
    unit: Shore A (servo assumes 30)
    keys: [scenario.fingers.shore_a]
    values: [12, 21, 30, 39, 50, 70, 90]
  # Actuators and timing.
  - axis: actuator_time_constant_ms
    unit: ms
    nominal: 3
    keys: [sim.world.actuator_time_constant_s]
    values: [0.0045, 0.006, 0.009, 0.012]
    x: [4.5, 6, 9, 12]
  - axis: extra_latency_frames
    unit: frames (2 ms)
    nominal: 0
    keys: [sim.world.command_delay_frames]
    values: [1, 2, 3, 4]
  # The grain: an offset of the whole scenario (the servo still plans for 5 mm).
  - axis: grain_radius_mm
    unit: mm (servo assumes 5)
    nominal: 5
    keys: [scenario.target.radius]
    values: [0.003, 0.004, 0.006, 0.007]
    x: [3, 4, 6, 7]
  - axis: grain_density
    unit: kg/m^3
    nominal: 1050
    keys: [scenario.target.density]
    values: [300, 600, 2000, 4000]
  # Imaging: exposure (motion blur) and sensor noise (the tracker's measurement noise).
  - axis: exposure_us
    unit: us
    nominal: 250
    keys: [scenario.camera.exposure_us]
    values: [500, 1000, 2000]
  - axis: noise_scale
    unit: x sensor noise sigma [1, 2]
    nominal: 1
    keys: [scenario.camera.noise_sigma]
    values: [[2.0, 4.0], [4.0, 8.0], [8.0, 16.0], [16.0, 32.0]]
    x: [2, 4, 8, 16]
