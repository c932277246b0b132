#pragma once
// Sub-pixel measurement of the tweezers tip: cross-sections behind a predicted tip give
// the silhouette's midline (its long axis, refined), and the profile along that midline
// gives the end of the silhouette where it crosses half-way between the dark inside and
// the local outside level (which may be the bright target when the tips close on it).
#include <algorithm>
#include <memory>
#include <vector>

#include "services/tracker/config.hpp"
#include "services/tracker/image.hpp"

namespace tweezers::tracker {

struct TipMeasurement {
  bool valid = false;
  double x = 0.0;  // local pixel coordinates of the extreme point
  double y = 0.0;
  double axis_x = 1.0;  // unit long axis toward the tip
  double axis_y = 0.0;
  double width = 0.0;    // silhouette width at the nearest usable cross-section [px]
  double quality = 0.0;  // usable cross-section fraction discounted by low contrast
  double sd = 0.0;       // standard deviation per axis from the fits' residuals [px]
};

class TipRefiner {
 public:
  TipRefiner(const TipConfig& config, double dark_delta);

  // (x0, y0): predicted tip, (ax, ay): predicted unit axis toward the tip; background and
  // dark: grey levels around and inside the silhouette. tracked: (x0, y0) is a track's
  // prediction (good to a px or so, the last frame's measure() beside it), not the coarse
  // acquisition scan's; the sections then read only as far as the last frame's widths
  // need.
  void measure(const ImageView& img, double x0, double y0, double ax, double ay, double background,
               double dark, bool tracked, TipMeasurement& out) noexcept;
  // The tip's motion over the exposure [px] (from the track's velocity; 0: none known).
  void set_blur(double bx, double by) noexcept {
    blur_x_ = bx;
    blur_y_ = by;
  }
  // Forgets what past frames taught (the point's taper).
  void forget() noexcept {
    taper_ = 0.0;
    tapers_ = 0;
    std::fill(last_width_.begin(), last_width_.end(), 0.0);
  }

 private:
  // The samples of a section around its dark run, for its dark area.
  struct AreaSums {
    int n = 0;
    double sum = 0.0;      // of the n samples' levels
    double outside = 0.0;  // mean level just outside both edges
  };
  // The dark run across (cx, cy) along (nx, ny), searched over +-half_width px.
  bool section(const ImageView& img, double cx, double cy, double nx, double ny, double half_width,
               double background, double dark, double& mid_x, double& mid_y, double& width,
               AreaSums* area = nullptr) noexcept;

  // The apex of a pointed end from the widths behind the midline's crossing s_cross
  // (taper_guess: the point's taper when none is learnt yet, 0: unknown); s_cross when
  // the end is not pointed.
  double pointed_end(const ImageView& img, double ox, double oy, double dx, double dy,
                     double s_cross, double shaft, double taper_guess, double background,
                     double dark) noexcept;
  // The sections behind s_cross (end_s_, their widths end_w_) and those on the point's
  // line (select_on_line); returns how many of those.
  int end_widths(const ImageView& img, double ox, double oy, double dx, double dy, double s_cross,
                 double shaft, double taper, double background, double dark) noexcept;
  // Copies the found sections whose widths lie on the point's line (not too thin, not on
  // its shoulder) into sel_s_/sel_w_; returns how many.
  int select_on_line(int found, double shaft) noexcept;
  // The apex where the line through the first m chosen widths reaches zero (with the learnt
  // taper's slope), or s_cross.
  double fit_apex(int m, double s_cross) noexcept;

  TipConfig config_;
  double dark_delta_;
  double blur_x_ = 0.0, blur_y_ = 0.0;
  std::vector<double> profile_;
  std::vector<double> mx_, my_, dist_, width_;
  std::vector<double> last_width_;  // each section's width in the last frame (0: none)
  std::unique_ptr<bool[]> use_;
  std::vector<double> end_s_, end_w_;  // every section behind the end
  std::vector<double> sel_s_, sel_w_;  // those on the point's line
  std::vector<AreaSums> end_area_;
  double end_sd_ = 0.0;  // the last end's standard deviation along the axis
  double taper_ = 0.0;   // width lost per px toward the apex, learnt over frames (0: none yet)
  int tapers_ = 0;       // frames it was learnt from
};

}  // namespace tweezers::tracker
