#include "services/trials/frame_overlay.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tweezers::trials {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Line widths and text sizes grow with the image, so a 320 px and a 1280 px frame read alike.
double size_unit(const cv::Mat& img) {
  return std::max(0.5, std::min(img.cols, img.rows) / 512.0);
}

int thickness(double unit) {
  return std::max(1, static_cast<int>(std::lround(1.5 * unit)));
}

}  // namespace

void draw_markers(cv::Mat& bgr, const Placement& place, const FrameState& state) {
  const double unit = size_unit(bgr);
  const int line = thickness(unit);
  if (state.target.valid) {
    const cv::Point2d c = place.to_image(state.target.u, state.target.v);
    // The ring sits just outside the grain, so the grain itself stays visible.
    const double r = (state.target_radius_px > 0.0 ? state.target_radius_px : 20.0) * place.scale;
    const int radius = std::max(4, static_cast<int>(std::lround(r + 3.0 * unit)));
    cv::circle(bgr,
               cv::Point(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y))),
               radius, kTargetColour, line, cv::LINE_AA);
  }
  if (state.tip.valid) {
    const cv::Point2d c = place.to_image(state.tip.u, state.tip.v);
    const cv::Point p(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
    const int arm = std::max(4, static_cast<int>(std::lround(9.0 * unit)));
    cv::line(bgr, p - cv::Point(arm, 0), p + cv::Point(arm, 0), kTipColour, line, cv::LINE_AA);
    cv::line(bgr, p - cv::Point(0, arm), p + cv::Point(0, arm), kTipColour, line, cv::LINE_AA);
  }
}

cv::Rect draw_label(cv::Mat& bgr, const std::string& text, cv::Point org, double font_scale,
                    const cv::Scalar& colour) {
  int baseline = 0;
  const int line = std::max(1, static_cast<int>(std::lround(font_scale * 2.0)));
  const cv::Size size = cv::getTextSize(text, kFont, font_scale, line, &baseline);
  const int pad = std::max(2, static_cast<int>(std::lround(4.0 * font_scale)));
  const cv::Rect box(org.x, org.y, size.width + 2 * pad, size.height + baseline + 2 * pad);
  const cv::Rect inside = box & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (inside.area() == 0) return inside;
  // A translucent dark box: the frame under it still shows.
  cv::Mat roi = bgr(inside);
  roi.convertTo(roi, -1, 0.35, 0.0);
  cv::putText(bgr, text, cv::Point(org.x + pad, org.y + pad + size.height), kFont, font_scale,
              colour, line, cv::LINE_AA);
  return inside;
}

std::string servo_text(const FrameState& state) {
  std::string s = "servo: no status yet";
  if (state.servo_known) {
    s = state.strategy.empty() ? std::string("servo") : state.strategy;
    if (state.phase > 0) s += ", phase " + std::to_string(state.phase);
    if (!state.grasp.empty()) s += ", grasp " + state.grasp;
  }
  return state.features_known ? s : s + "; no features";
}

cv::Mat draw_video_frame(const cv::Mat& gray, const Placement& place, const FrameState& state,
                         const std::string& title) {
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw std::invalid_argument("draw_video_frame: want a non-empty mono8 image");
  }
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  draw_markers(bgr, place, state);
  const double unit = size_unit(bgr);
  const double font = 0.5 * unit;
  const int margin = static_cast<int>(std::lround(6.0 * unit));
  const cv::Scalar white(255, 255, 255);
  const cv::Rect top = draw_label(bgr, title, {margin, margin}, font, white);
  char t[32];
  std::snprintf(t, sizeof t, "t = %.3f s", state.t_s);
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(t, kFont, font, 1, &baseline);
  draw_label(bgr, t, {bgr.cols - ts.width - 3 * margin, margin}, font, white);
  // Same font as the title: the label is as tall as the title's box.
  draw_label(bgr, servo_text(state), {margin, bgr.rows - top.height - margin}, font, white);
  if (!state.outcome.empty()) {
    const cv::Scalar colour = state.grasped ? kCatchColour : kFailColour;
    std::string word = state.outcome;
    std::transform(word.begin(), word.end(), word.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    const double big = 1.2 * unit;
    const cv::Size ws = cv::getTextSize(word, kFont, big, 2, &baseline);
    draw_label(bgr, word, {(bgr.cols - ws.width) / 2, top.y + top.height + margin}, big, colour);
  }
  return bgr;
}

}  // namespace tweezers::trials
