#pragma once
// The paper's Figs. 11-13 view of one trial: frames every 33 ms side by side, from the
// tracker's first sight of the grain to the outcome, each panel cropped round the grain
// and the tweezers' tip with its time written on it. Frames are offered in time order;
// only those nearest the panel times are kept (copies), the last max_panels of them.
#include <cstddef>
#include <deque>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "services/trials/frame_overlay.hpp"

namespace tweezers::trials {

struct FilmstripOptions {
  double step_s = 0.033;        // the paper's spacing
  std::size_t max_panels = 12;  // the last ones, ending at the outcome
  std::size_t columns = 6;      // panels per row
  int panel_px = 200;           // a panel's side
  int min_crop_px = 120;        // smallest crop side, in the offered images' pixels
};

class Filmstrip {
 public:
  explicit Filmstrip(FilmstripOptions options = {});

  // gray: mono8, copied if kept. Frames before the first sight (a valid target) are kept
  // only until one comes: a trial whose grain is never tracked shows its start.
  void offer(const cv::Mat& gray, const Placement& place, const FrameState& state);
  std::size_t panels() const { return panels_.size(); }
  // The trial time of the first frame with a tracked target, if one came.
  std::optional<double> first_sight() const { return sighted_ ? t0_ : std::optional<double>(); }
  // The strip: `title` over the panels, left to right and top to bottom. Throws
  // std::logic_error when no frame was offered.
  cv::Mat compose(const std::string& title) const;

 private:
  struct Panel {
    long long slot = 0;  // panel time = t0_ + slot * step (the outcome's own time for the last)
    double want_s = 0.0;
    cv::Mat gray;
    Placement place;
    FrameState state;
  };
  int crop_side(const cv::Size& image) const;
  // centre: the previous panel's, used when this one knows neither grain nor tip; set to
  // this one's.
  cv::Mat draw_panel(const Panel& p, int side, cv::Point2d& centre) const;

  FilmstripOptions o_;
  std::deque<Panel> panels_;
  std::optional<double> t0_;  // first sight (or first frame, until a sight)
  bool sighted_ = false;
  bool closed_ = false;  // the outcome's frame is in: later frames are not the trial's
};

}  // namespace tweezers::trials
