# The side camera of docs/frames.md, read by model::Camera::from_yaml_file.
# Basler A504k as in the paper (Sec. IV-A): 1280 x 1024 mono8.
width: 1280
height: 1024
# Focal length [px]: the work area, about 0.27 m x 0.21 m at 0.5 m, fills the sensor
# (1280 px * 0.5 m / 0.27 m = 2370 px); the 5 mm-radius grain is then 2370 * 0.005 / 0.5
# = 24 px in radius [assumption, from the sensor size and the scene].
fx: 2370.0
fy: 2370.0
cx: 639.5
cy: 511.5
# Camera centre in the world [m]: 0.5 m in front of the plane y = 0, centred on the
# work area ahead of the home tip (tip at x = 0, z = 0.035; table z = 0 near the bottom
# edge, grain coming from +x on the right) [assumption].
position: [0.06, -0.5, 0.09]
# R_WC = Rz(yaw) Ry(pitch) Rx(roll): roll -90 deg gives x_C = x_W, y_C = -z_W, z_C = y_W.
rpy_deg: [-90.0, 0.0, 0.0]
# Points nearer than this along the optical axis are not projected [m].
min_depth: 0.05
