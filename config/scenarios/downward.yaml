# Case (iii) of the paper (Sec. III-B-3, Fig. 13): the grain falls past the tweezers; the
# hand moves in all directions from the first frame, matching the grain's velocity so
# the closing tips do not flip it.
#
# Paper, Sec. IV-B: "The target is released above and below 20 [cm] from the initial
# height of the tweezers in case (ii) and (iii), respectively. The initial velocity of
# the target is set as 0.0 [m/s] and 1.1 [m/s] respectively." These cannot all hold for a
# grain falling onto the tips: from rest 20 cm above it passes them at sqrt(2 g h) =
# sqrt(2 * 9.81 * 0.20) = 1.98 m/s (kept as downward_20cm.yaml), and a grain released
# below them at 1.1 m/s never reaches them. The reading used here keeps the paper's
# 1.1 m/s as the grain's speed when it comes down past the tweezers' height: from rest,
# that is a drop of h = v^2 / (2 g) = 1.1^2 / (2 * 9.81) = 0.0617 m. Released 5.8-6.6 cm
# above the tips it passes them at 1.07-1.14 m/s, 106-116 ms after release, and is in
# the camera's view from the release (the view's top edge is ~16 cm above the tips), so
# the servo sees it start from rest.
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
  start_z: [0.058, 0.066]   # 1.1 m/s at the tips' height: h = 1.1^2 / (2 g) = 6.2 cm
  velocity_x: [-0.05, 0.0]
  velocity_y: [-0.01, 0.01]
  velocity_z: [0.0, 0.0]    # from rest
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
