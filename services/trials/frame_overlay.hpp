#pragma once
// What the trial videos and filmstrips draw over a camera frame: the tracked target and
// tip, the servo's state and the trial's outcome. Plain data in, BGR pixels out (OpenCV
// drawing); nothing here knows DDS or where the frame came from.
#include <opencv2/core.hpp>
#include <string>

namespace tweezers::trials {

// A tracked image point in full-sensor pixels.
struct TrackedPoint {
  bool valid = false;
  double u = 0.0;
  double v = 0.0;
};

// One frame's state as the video shows it.
struct FrameState {
  double t_s = 0.0;  // trial time on the sim's clock
  TrackedPoint target;
  double target_radius_px = 0.0;  // full-sensor pixels; 0: unknown (a default ring)
  TrackedPoint tip;
  bool features_known = false;  // vision/features of this very frame came
  bool servo_known = false;     // a servo/status of this trial up to this frame exists
  std::string strategy;         // "plane", "upward", "downward", "none"
  int phase = 0;
  std::string grasp;     // "wait", "approach", "close", "verify", "done", "failed"
  std::string outcome;   // "" while the trial runs
  bool grasped = false;  // the outcome is a catch
  // The sim's ground truth, where it says: not drawn, only where a filmstrip panel is cut
  // (the tracker loses the grain behind the tips just when the catch is worth seeing).
  TrackedPoint true_target;
  TrackedPoint true_tip;
};

// Where an image lies on the sensor: image pixel (x, y) shows sensor point
// (origin_u + x / scale, origin_v + y / scale). A frame box-averaged by an integer factor
// f from a region of interest at (roi_x, roi_y) has origin roi + (f - 1) / 2, scale 1 / f.
struct Placement {
  double origin_u = 0.0;
  double origin_v = 0.0;
  double scale = 1.0;

  cv::Point2d to_image(double u, double v) const {
    return {(u - origin_u) * scale, (v - origin_v) * scale};
  }
  // The placement of the part of this image inside `crop`, drawn `zoom` times larger.
  Placement cropped(const cv::Rect& crop, double zoom) const {
    return {origin_u + crop.x / scale, origin_v + crop.y / scale, scale * zoom};
  }
};

// Marker colours (BGR), shared by the video, the filmstrip and their tests.
inline const cv::Scalar kTargetColour{0, 140, 255};  // orange ring round the target
inline const cv::Scalar kTipColour{255, 255, 0};     // cyan cross on the tweezers' tip
inline const cv::Scalar kCatchColour{60, 200, 60};   // a grasped outcome
inline const cv::Scalar kFailColour{60, 60, 230};    // any other outcome

// The ring round a valid target and the cross on a valid tip; invalid points draw nothing.
void draw_markers(cv::Mat& bgr, const Placement& place, const FrameState& state);

// Text in `colour` on a dark box, legible on any background; org is its top-left corner.
// Returns the box drawn.
cv::Rect draw_label(cv::Mat& bgr, const std::string& text, cv::Point org, double font_scale,
                    const cv::Scalar& colour);

// "upward, phase 2, grasp close" (or "servo: no status yet"), and "; no features" when
// the tracker's features of the frame did not come.
std::string servo_text(const FrameState& state);

// A video frame, as big as `gray` (mono8): the frame in colour with the markers, `title`
// and the time at the top, the servo's state at the bottom and, once decided, the outcome.
cv::Mat draw_video_frame(const cv::Mat& gray, const Placement& place, const FrameState& state,
                         const std::string& title);

}  // namespace tweezers::trials
