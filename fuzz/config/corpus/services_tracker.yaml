# tweezers-tracker: feature extraction from camera/frame (services/tracker/README.md).
# Every key is optional (the values below are the built-in defaults, tuned on the
# simulator's frames); unknown keys are refused.
max_width: 1280          # workspace size; larger frames are refused
max_height: 1024
lost_after: 1            # frames a feature may fail in its ROI before whole-frame re-acquisition

acquisition:
  subsample: 8           # scan every 8th pixel of every 8th row (must stay <= 1.5 * min radius)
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
  from: left             # the border the tweezers enter from (the hand is at -x)
  sections: 10           # cross-sections behind the tip that refine the long axis
  section_start_px: 3
  section_spacing_px: 2
  half_width_px: 16      # cross-section half-length: must exceed the silhouette's half-width
  search_px: 24          # how far past the predicted tip its end is searched (covers the scan step)
  min_quality: 0.3
  marker:                # a bright round marker at the tip: the tip is then its centre
    enabled: false
    min_radius_px: 2
    max_radius_px: 8

filter:
  alpha: 0.6             # alpha-beta gains (stable for 0 < beta < 4 - 2 alpha)
  beta: 0.2
  predict_s: 0.0         # report positions this far ahead of the exposure (pipeline latency)
  nominal_dt_s: 0.001    # frame period assumed when stamps do not advance
  gate_px: 20            # a larger jump restarts the filter

# The camera/frame deadline is not set here: every node derives it from --camera-rate
# (runtime/deadlines.hpp), so the tracker requests what the sim or the frame
# grabber offers.
