#include "services/trials/plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tweezers::trials {

namespace {

constexpr int kLeft = 80, kRight = 30, kTop = 50, kBottom = 60;

cv::Scalar bgr(int rgb) {
  return cv::Scalar(rgb & 0xff, (rgb >> 8) & 0xff, (rgb >> 16) & 0xff);
}

struct Range {
  double lo = 0.0, hi = 1.0;
  void pad() {
    if (hi - lo < 1e-12) {
      lo -= 0.5;
      hi += 0.5;
    }
    const double m = 0.05 * (hi - lo);
    lo -= m;
    hi += m;
  }
};

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about n ticks.
double tick_step(double span, int n) {
  const double raw = span / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * mag;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

class Canvas {
 public:
  Canvas(const PlotSpec& spec, Range x, Range y)
      : spec_(spec),
        x_(x),
        y_(y),
        img_(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255)) {}

  cv::Point2d to_px(double x, double y) const {
    const double w = spec_.width - kLeft - kRight, h = spec_.height - kTop - kBottom;
    const double px = kLeft + (x - x_.lo) / (x_.hi - x_.lo) * w;
    double fy = (y - y_.lo) / (y_.hi - y_.lo);
    if (!spec_.invert_y) fy = 1.0 - fy;
    return {px, kTop + fy * h};
  }

  void axes() {
    const cv::Scalar grid(225, 225, 225), ink(40, 40, 40);
    const double xs = tick_step(x_.hi - x_.lo, 8), ys = tick_step(y_.hi - y_.lo, 6);
    for (double t = std::ceil(x_.lo / xs) * xs; t <= x_.hi; t += xs) {
      const auto a = to_px(t, y_.lo), b = to_px(t, y_.hi);
      cv::line(img_, a, b, grid, 1, cv::LINE_AA);
      cv::putText(img_, fmt(t), {static_cast<int>(a.x) - 12, spec_.height - kBottom + 20},
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1, cv::LINE_AA);
    }
    for (double t = std::ceil(y_.lo / ys) * ys; t <= y_.hi; t += ys) {
      const auto a = to_px(x_.lo, t), b = to_px(x_.hi, t);
      cv::line(img_, a, b, grid, 1, cv::LINE_AA);
      cv::putText(img_, fmt(t), {8, static_cast<int>(a.y) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink,
                  1, cv::LINE_AA);
    }
    cv::rectangle(img_, {kLeft, kTop}, {spec_.width - kRight, spec_.height - kBottom}, ink, 1);
    cv::putText(img_, spec_.title, {kLeft, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.65, ink, 1,
                cv::LINE_AA);
    cv::putText(img_, spec_.x_label, {spec_.width / 2 - 60, spec_.height - 15},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1, cv::LINE_AA);
    cv::putText(img_, spec_.y_label, {8, kTop - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1,
                cv::LINE_AA);
  }

  void polyline(const Series& s) {
    const cv::Scalar c = bgr(s.color_bgr);
    for (std::size_t i = 1; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (s.dashed && (i / 4) % 2 == 1) continue;
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      cv::line(img_, to_px(s.x[i - 1], s.y[i - 1]), to_px(s.x[i], s.y[i]), c, 2, cv::LINE_AA);
    }
  }

  void legend(const std::vector<Series>& series) {
    int y = kTop + 20;
    for (const auto& s : series) {
      const int x = spec_.width - kRight - 190;
      cv::line(img_, {x, y - 4}, {x + 25, y - 4}, bgr(s.color_bgr), 2, cv::LINE_AA);
      cv::putText(img_, s.label, {x + 32, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
      y += 20;
    }
  }

  void bar(double x0, double x1, double y, int rgb) {
    cv::rectangle(img_, to_px(x0, 0.0), to_px(x1, y), bgr(rgb), cv::FILLED);
  }

  void save(const std::string& path) const {
    bool ok = false;
    try {
      ok = cv::imwrite(path, img_);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) throw std::runtime_error("cannot write plot '" + path + "'");
  }

 private:
  PlotSpec spec_;
  Range x_, y_;
  cv::Mat img_;
};

}  // namespace

void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<Series>& series) {
  Range x{INFINITY, -INFINITY}, y{INFINITY, -INFINITY};
  for (const auto& s : series) {
    for (double v : s.x) {
      if (std::isfinite(v)) x.lo = std::min(x.lo, v), x.hi = std::max(x.hi, v);
    }
    for (double v : s.y) {
      if (std::isfinite(v)) y.lo = std::min(y.lo, v), y.hi = std::max(y.hi, v);
    }
  }
  if (!std::isfinite(x.lo)) x = {0.0, 1.0};
  if (!std::isfinite(y.lo)) y = {0.0, 1.0};
  x.pad();
  y.pad();
  if (spec.equal_aspect) {
    const double w = spec.width - kLeft - kRight, h = spec.height - kTop - kBottom;
    const double scale = std::max((x.hi - x.lo) / w, (y.hi - y.lo) / h);
    const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
    x = {cx - 0.5 * scale * w, cx + 0.5 * scale * w};
    y = {cy - 0.5 * scale * h, cy + 0.5 * scale * h};
  }
  Canvas c(spec, x, y);
  c.axes();
  for (const auto& s : series) c.polyline(s);
  c.legend(series);
  c.save(path);
}

void write_histogram(const std::string& path, const PlotSpec& spec,
                     const std::vector<double>& values, int bins) {
  if (bins < 1) throw std::invalid_argument("histogram needs at least one bin");
  Range x{0.0, 1.0};
  if (!values.empty()) {
    x.lo = *std::min_element(values.begin(), values.end());
    x.hi = *std::max_element(values.begin(), values.end());
    if (x.hi - x.lo < 1e-9) x.hi = x.lo + 1.0;
  }
  std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
  const double width = (x.hi - x.lo) / bins;
  for (double v : values) {
    auto b = static_cast<std::size_t>((v - x.lo) / width);
    counts[std::min(b, counts.size() - 1)] += 1.0;
  }
  Range y{0.0, std::max(1.0, *std::max_element(counts.begin(), counts.end()) * 1.08)};
  Range xr = x;
  xr.pad();
  Canvas c(spec, xr, y);
  c.axes();
  for (int i = 0; i < bins; ++i) {
    c.bar(x.lo + i * width, x.lo + (i + 1) * width, counts[static_cast<std::size_t>(i)], 0x1f77b4);
  }
  c.save(path);
}

}  // namespace tweezers::trials
