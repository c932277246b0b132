# Case (iii) of the paper, read literally (Sec. IV-B): released from rest 20 cm above the
# tweezers. Kept for the record, not run by the trial runner (which runs downward.yaml):
# the grain passes the tips at ~2 m/s, beyond what this hand reaches by pitching the
# tweezers (~1.0-1.3 m/s), so it stays out of reach (docs/design/downward-intercept.md).
#
# Release: 20 cm above the tweezers' initial height at 0.0 m/s (paper Sec. IV-B; the
# physically consistent pairing of the paper's heights and speeds, see upward.yaml). It
# enters the top of the view (~10 cm above the tips) at ~1.4 m/s and would pass the tips'
# height at 1.98 m/s, so the tips must travel down with it while closing.
# x and z are relative to the tweezers tip's initial position; y is absolute.
case: downward
duration_s: 0.8
window_s: 0.2
hold_s: 0.1
target:
  radius: 0.005
  density: 1050
  start_x: [0.005, 0.03]
  start_y: [-0.003, 0.003]
  start_z: [0.20, 0.20]     # paper: released 20 cm from the tweezers' height
  velocity_x: [-0.05, 0.0]
  velocity_y: [-0.01, 0.01]
  velocity_z: [0.0, 0.0]    # paper: dropped at 0.0 m/s
  table_friction: [0.0, 0.0]
  restitution: 0.3
fingers:
  shore_a: 50
  friction_scale: [0.9, 1.1]
camera:
  fps: 500
  exposure_us: 250
  noise_sigma: [1.0, 2.0]
  motion_blur: true
