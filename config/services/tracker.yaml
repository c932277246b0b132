# tweezers-tracker: feature extraction from camera/frame (services/tracker/README.md).
# Every key is optional (the values below are the built-in defaults, tuned on the
# simulator's frames); unknown keys are refused.
max_width: 1280          # workspace size; larger frames are refused
max_height: 1024
lost_after: 1            # frames a feature may fail in its ROI before whole-frame re-acquisition

acquisition:
  # subsample: scan every n-th pixel of every n-th row. Left out, it is derived from
  # target.min_radius_px and tip.shaft_width_px: min(sqrt 2 * min radius, shaft / 2),
  # 8 px here (every disc of 6 px radius holds a sample, consecutive scan rows cross the
  # shaft); larger features give a faster scan. If set, it must stay <= 1.5 * min radius.
  bright_delta: 40       # target pixels are this much above the background mode
  dark_delta: 30         # tweezers pixels are this much below it
  min_target_samples: 2
  min_tip_samples: 8

target:
  min_radius_px: 6
  max_radius_px: 60
  rays: 32               # radial edge searches per circle fit
  search_px: 8           # edge search half-range around the predicted radius
  min_inlier_fraction: 0.5
  min_quality: 0.3

tip:
  from: auto             # the border the tweezers enter from: auto (the silhouette's end nearer a border), left, right, top, bottom
  sections: 10           # cross-sections behind the tip that refine the long axis
  section_start_px: 3
  section_spacing_px: 2
  half_width_px: 16      # cross-section half-length: must exceed the silhouette's half-width
  search_px: 24          # how far past the predicted tip its end is searched (covers the scan step)
  shaft_width_px: 24     # the silhouette's width away from its point (sets the scan step, above)
  min_quality: 0.3
  marker:                # a bright round marker at the tip: the tip is then its centre
    enabled: false
    min_radius_px: 2
    max_radius_px: 8

filter:
  # A constant-acceleration Kalman filter per feature (services/tracker/README.md: the
  # step and ramp responses these values give).
  predict_s: 0.0         # report positions this far ahead of the exposure (pipeline latency)
  nominal_dt_s: 0.001    # frame period assumed when stamps do not advance
  target_jerk_px_s3: 2.0e7  # process noise: rms jerk of the target's image motion
  tip_jerk_px_s3: 1.0e8     # and of the tip's (the hand moves it)
  max_speed_px_s: 25000     # a new track's velocity is unknown up to this (its second frame's gate)
  max_accel_px_s2: 2.0e6
  gate_nis: 100          # innovations beyond this NIS (chi-square, 2 dof; 100 = ten sigma) are not fused
  jump_frames: 2         # this many rejected measurements in a row restart the track there
  coast_frames: 3        # frames without a measurement before the track counts as lost
  target_min_sd_px: 0.04    # floors of a measurement's standard deviation per axis
  tip_min_sd_px: 0.12

# The camera/frame deadline is not set here: every node derives it from --camera-rate
# (runtime/deadlines.hpp), so the tracker requests what the sim or the frame
# grabber offers.
