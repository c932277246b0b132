#pragma once
// The tracker's per-frame step: tracking of the target and the tweezers tip around
// their predicted positions, whole-frame acquisition when either is not tracked (at
// start, lost, or its prediction too uncertain for its ROI), and a gated
// constant-acceleration Kalman filter for each (track.hpp). step() is noexcept, allocates nothing
// (all workspace is sized at construction) and reports positions in full-sensor pixels.
#include <cstdint>

#include "services/tracker/acquisition.hpp"
#include "services/tracker/config.hpp"
#include "services/tracker/image.hpp"
#include "services/tracker/target.hpp"
#include "services/tracker/tip.hpp"
#include "services/tracker/track.hpp"

namespace tweezers::tracker {

enum class StepStatus {
  kOk,          // processed (each feature says whether it was found)
  kEmptyImage,  // no data or smaller than 2x2
  kTooLarge,    // larger than the workspace (config max_width / max_height)
};
const char* to_string(StepStatus s) noexcept;

struct FeatureEstimate {
  bool valid = false;    // measured in this frame and accepted by the track's gate
  double quality = 0.0;  // 0..1
  double u = 0.0;        // filtered, at exposure start + filter.predict_s [px, full sensor]
  double v = 0.0;
  double du = 0.0;  // [px/s]
  double dv = 0.0;
  double measured_u = 0.0;  // this frame's raw measurement (mid-exposure position)
  double measured_v = 0.0;
  bool acquired = false;  // found by whole-frame acquisition in this frame
  double sd_px = 0.0;     // 1-sigma of u and of v [px] (fit residuals and filter covariance)
};

struct TrackerOutput {
  FeatureEstimate target;
  FeatureEstimate tip;
  double target_radius_px = 0.0;
  double tip_axis_u = 0.0;  // unit long axis of the tweezers toward the tip
  double tip_axis_v = 0.0;
  double background = 0.0;
  bool acquisition_ran = false;
  // Filter restarts since construction or reset(): a feature lost, or a jump no motion
  // could explain.
  std::uint64_t target_restarts = 0;
  std::uint64_t tip_restarts = 0;
  std::uint64_t processing_ns = 0;
};

class Tracker {
 public:
  explicit Tracker(const TrackerConfig& config);

  // exposure_start_ns: the frame's stamp (Frame.trace.exposure_ns); exposure_us: its
  // exposure time (Frame.exposure_us, 0 = unknown or negligible).
  StepStatus step(const ImageView& img, std::uint64_t exposure_start_ns, TrackerOutput& out,
                  std::uint32_t exposure_us = 0) noexcept;
  // Forget both tracks and every level, size and axis learnt from past frames (a new
  // trial): the next step acquires over the whole frame, and from then on the output is
  // what a new Tracker would give on the same frames.
  void reset() noexcept;
  const TrackerConfig& config() const noexcept { return config_; }

 private:
  struct Track {
    bool tracking = false;
    int misses = 0;
  };
  void measure_target(const ImageView& img, double x, double y, double r, bool predicted) noexcept;
  void measure_tip(const ImageView& img, double x, double y, double ax, double ay,
                   bool predicted) noexcept;
  void miss(Track& t) noexcept;
  // Each feature measured around its track's prediction (or left to acquisition when the
  // prediction is too uncertain for its ROI).
  void track_target(const ImageView& img, std::uint64_t stamp_ns) noexcept;
  void track_tip(const ImageView& img, std::uint64_t stamp_ns) noexcept;
  void acquire(const ImageView& img, TrackerOutput& out) noexcept;
  void publish(std::uint64_t stamp_ns, double to_start_s, TrackerOutput& out) noexcept;
  // Half-size of the square around a feature that its refiner reads.
  double target_reach(double radius) const noexcept;
  double tip_reach() const noexcept;

  const TrackerConfig config_;
  Acquirer acquirer_;
  TargetRefiner target_refiner_;
  TipRefiner tip_refiner_;
  TargetRefiner marker_refiner_;  // the tip marker's circle fit (tip.marker)
  FeatureTrack target_filter_;
  FeatureTrack tip_filter_;
  Track target_track_;
  Track tip_track_;
  AcquisitionResult acq_;
  TargetMeasurement target_m_;
  TipMeasurement tip_m_;
  double background_ = 0.0;
  double exposure_s_ = 0.0;  // this frame's
  double acq_ox_ = 0.0;      // this frame's origin on the sensor
  double acq_oy_ = 0.0;
  double dark_ = 0.0;
  double radius_ = 0.0;
  double marker_radius_ = 0.0;
  double axis_x_ = 1.0;
  double axis_y_ = 0.0;
};

}  // namespace tweezers::tracker
