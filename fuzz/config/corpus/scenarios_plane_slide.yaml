# Case (i) of the paper (Sec. III-B-1, Fig. 9 and 11): a 5 mm-radius plastic sphere
# slides on the table (z = 0) toward the hand (-x). The tweezers start in the air, touch
# down (soft-finger -> point contact at the passive joint), slide along the table and
# close on the grain.
#
# The paper gives no sliding speed for case (i); 0.3-0.45 m/s is an assumption that
# crosses the ~0.27 m wide view in about 0.6 s, leaving the 200 ms window to the servo.
# Positions x and z are relative to the tweezers tip's initial position; y is absolute.
case: plane
duration_s: 0.8    # hard stop of a trial; the window decides long before
window_s: 0.2      # paper Sec. IV-C: grasp within 200 ms of the vision sensor seeing it
hold_s: 0.1        # held and moving with the tips for 100 ms = grasped
target:
  radius: 0.005          # paper Sec. IV-B
  density: 1050          # polystyrene (assumption: "plastic sphere")
  start_x: [0.14, 0.17]  # just outside the image's right edge: it slides into view
  start_y: [-0.003, 0.003]  # a few mm off the tweezers' plane; the open tips cover it
  velocity_x: [-0.45, -0.30]
  velocity_y: [-0.01, 0.01]  # "moving diagonally to the long axis" (Sec. IV-C)
  velocity_z: [0.0, 0.0]
  table_friction: [0.02, 0.06]  # rolling plastic ball on a table: lumped resistance
  restitution: 0.3
fingers:
  shore_a: 30              # paper Sec. IV-B: silicone of hardness 30 (softer, larger mu_r)
  friction_scale: [0.9, 1.1]
camera:
  fps: 500                 # paper Sec. IV-A: 1280x1024 at 500 fps
  exposure_us: 250
  noise_sigma: [1.0, 2.0]
  motion_blur: true
