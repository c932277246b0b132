#include "services/trials/filmstrip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tweezers::trials {

namespace {

constexpr int kGap = 4;        // white between panels
constexpr int kTitleH = 30;    // the title line's height
constexpr int kMarginPx = 12;  // around the grain and tip in a crop, image pixels

// What a panel frames: grain and tip, from the ground truth where it says, else tracked.
struct Framing {
  std::optional<cv::Point2d> target;
  std::optional<cv::Point2d> tip;
};

Framing framing(const Placement& place, const FrameState& s) {
  auto pick = [&](const TrackedPoint& truth,
                  const TrackedPoint& tracked) -> std::optional<cv::Point2d> {
    const TrackedPoint& p = truth.valid ? truth : tracked;
    if (!p.valid) return std::nullopt;
    return place.to_image(p.u, p.v);
  };
  return {pick(s.true_target, s.target), pick(s.true_tip, s.tip)};
}

// The middle of what a panel should show: grain and tip, else whichever is known.
std::optional<cv::Point2d> focus(const Placement& place, const FrameState& s) {
  const Framing f = framing(place, s);
  if (f.target && f.tip) return (*f.target + *f.tip) * 0.5;
  return f.target ? f.target : f.tip;
}

}  // namespace

Filmstrip::Filmstrip(FilmstripOptions options) : o_(options) {
  if (!(o_.step_s > 0.0) || o_.max_panels == 0 || o_.columns == 0 || o_.panel_px < 16 ||
      o_.min_crop_px < 8) {
    throw std::invalid_argument("filmstrip: step, panels, columns and sizes must be positive");
  }
}

void Filmstrip::offer(const cv::Mat& gray, const Placement& place, const FrameState& state) {
  if (closed_ || gray.empty()) return;
  if (state.target.valid && !sighted_) {
    // The first sight starts the strip afresh: what came before shows an empty scene.
    sighted_ = true;
    panels_.clear();
    t0_ = state.t_s;
  }
  if (!t0_) t0_ = state.t_s;
  if (state.t_s < *t0_) return;
  const long long slot = std::llround((state.t_s - *t0_) / o_.step_s);
  const double want = *t0_ + static_cast<double>(slot) * o_.step_s;
  const bool decided = !state.outcome.empty();
  auto keep = [&](Panel& p) {
    p.slot = slot;
    p.want_s = decided ? state.t_s : want;
    gray.copyTo(p.gray);
    p.place = place;
    p.state = state;
  };
  if (!panels_.empty() && panels_.back().slot == slot) {
    // The outcome's frame always ends the strip; else the frame nearest the panel time wins.
    if (decided || std::abs(state.t_s - want) < std::abs(panels_.back().state.t_s - want)) {
      keep(panels_.back());
    }
  } else {
    panels_.emplace_back();
    keep(panels_.back());
    if (panels_.size() > o_.max_panels) panels_.pop_front();
  }
  closed_ = decided;
}

int Filmstrip::crop_side(const cv::Size& image) const {
  // One side for every panel, so they share a scale: the widest grain-to-tip span, framed.
  double span = 0.0;
  for (const Panel& p : panels_) {
    const double r =
        p.state.target_radius_px > 0.0 ? p.state.target_radius_px * p.place.scale : 10.0;
    if (const Framing f = framing(p.place, p.state); f.target && f.tip) {
      const cv::Point2d d = *f.target - *f.tip;
      span = std::max(span, std::max(std::abs(d.x), std::abs(d.y)) + 2.0 * r);
    } else {
      span = std::max(span, 2.0 * r);
    }
  }
  const int side = static_cast<int>(std::ceil(span)) + 2 * kMarginPx;
  return std::min(std::max(side, o_.min_crop_px), std::min(image.width, image.height));
}

cv::Mat Filmstrip::draw_panel(const Panel& p, int side, cv::Point2d& centre) const {
  // Nothing known of grain or tip: the previous panel's framing.
  centre = focus(p.place, p.state).value_or(centre);
  const int x =
      std::clamp(static_cast<int>(std::lround(centre.x - side / 2.0)), 0, p.gray.cols - side);
  const int y =
      std::clamp(static_cast<int>(std::lround(centre.y - side / 2.0)), 0, p.gray.rows - side);
  const cv::Rect crop(x, y, side, side);
  cv::Mat scaled;
  cv::resize(p.gray(crop), scaled, cv::Size(o_.panel_px, o_.panel_px), 0, 0,
             side > o_.panel_px ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat bgr;
  cv::cvtColor(scaled, bgr, cv::COLOR_GRAY2BGR);
  draw_markers(bgr, p.place.cropped(crop, static_cast<double>(o_.panel_px) / side), p.state);
  const double font = 0.45 * o_.panel_px / 200.0;
  char t[32];
  std::snprintf(t, sizeof t, "+%.0f ms", (p.state.t_s - t0_.value_or(0.0)) * 1e3);
  draw_label(bgr, t, {3, 3}, font, cv::Scalar(255, 255, 255));
  const std::string what = p.state.outcome.empty() ? p.state.grasp : p.state.outcome;
  if (!what.empty()) {
    const cv::Scalar colour = p.state.outcome.empty()
                                  ? cv::Scalar(255, 255, 255)
                                  : (p.state.grasped ? kCatchColour : kFailColour);
    int baseline = 0;
    const cv::Size ts = cv::getTextSize(what, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    draw_label(bgr, what, {3, o_.panel_px - ts.height - baseline - 14}, font, colour);
  }
  return bgr;
}

cv::Mat Filmstrip::compose(const std::string& title) const {
  if (panels_.empty()) throw std::logic_error("filmstrip: no frame was offered");
  const int side = crop_side(panels_.front().gray.size());
  const std::size_t n = panels_.size();
  const int cols = static_cast<int>(std::min(n, o_.columns));
  const int rows = static_cast<int>((n + o_.columns - 1) / o_.columns);
  const int cell = o_.panel_px + kGap;
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
  // A strip of few panels is widened to its title.
  const int width = std::max(cols * cell + kGap, ts.width + 2 * kGap + 4);
  cv::Mat strip(kTitleH + rows * cell, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, title, {kGap + 2, kTitleH - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::Point2d centre(panels_.front().gray.cols / 2.0, panels_.front().gray.rows / 2.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
    // A panel cropped from a frame smaller than the side (a small ROI) is resized anyway.
    const Panel& p = panels_[i];
    const int s = std::min({side, p.gray.cols, p.gray.rows});
    draw_panel(p, s, centre)
        .copyTo(strip(cv::Rect(kGap + c * cell, kTitleH + r * cell, o_.panel_px, o_.panel_px)));
  }
  return strip;
}

}  // namespace tweezers::trials
