# Case (ii) of the paper (Sec. III-B-2, Fig. 6, 10 and 12): the grain is shot upward and
# caught near the top of its parabola, where it is slow (phase I servoes u only, phase II
# u and v once the grain's speed drops).
#
# Release: 20 cm below the tweezers' initial height (paper Sec. IV-B). The paper pairs
# the releases with speeds 0.0 and 1.1 m/s, but neither can lift a grain 20 cm: rising
# h = 0.20 m needs v0 >= sqrt(2 g h) = 1.98 m/s (1.1 m/s stops 6.2 cm above release). So
# v0 is 2.05-2.15 m/s: the apex lies 1-3.5 cm above the tips, reached ~0.21 s after
# release, and the grain passes the tips' height at 0.5-0.9 m/s, decelerating.
# x and z are relative to the tweezers tip's initial position; y is absolute.
case: upward
duration_s: 0.8
window_s: 0.2
hold_s: 0.1
target:
  radius: 0.005
  density: 1050
  start_x: [0.01, 0.04]     # a little ahead of the tip: the servo must move in u too
  start_y: [-0.003, 0.003]
  start_z: [-0.20, -0.20]   # paper: released 20 cm from the tweezers' height
  velocity_x: [-0.08, 0.0]
  velocity_y: [-0.01, 0.01]
  velocity_z: [2.05, 2.15]  # >= 1.98 m/s to reach the tips; see above
  table_friction: [0.0, 0.0]  # no table in the air cases
  restitution: 0.3
fingers:
  shore_a: 50               # paper Sec. IV-B: hardness 50 (stiffer, holds soft-finger)
  friction_scale: [0.9, 1.1]
camera:
  fps: 500
  exposure_us: 250
  noise_sigma: [1.0, 2.0]
  motion_blur: true
