#include "services/monitor/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "common/clock.hpp"
#include "services/monitor/background_thread.hpp"

namespace tweezers::monitor {

namespace {

// How long a JPEG request keeps frames coming without another.
constexpr std::uint64_t kWatchNs = 3'000'000'000ULL;

}  // namespace

CameraView::CameraView(std::size_t max_bytes, double max_fps, int max_width)
    : min_interval_ns_(max_fps > 0.0 ? static_cast<std::uint64_t>(1e9 / max_fps) : 100'000'000ULL),
      max_width_(std::max(16, max_width)),
      buffer_(max_bytes) {
  thread_ = std::thread([this] { run(); });
}

CameraView::~CameraView() {
  {
    std::lock_guard lock(frame_mutex_);
    stop_ = true;
  }
  frame_ready_.notify_all();
  thread_.join();
}

bool CameraView::offer(const FrameView& f, std::uint64_t now_ns) noexcept {
  if (waiting_.load(std::memory_order_relaxed) == 0 &&
      now_ns > watched_until_ns_.load(std::memory_order_relaxed)) {
    return false;
  }
  if (now_ns < last_copy_ns_.load(std::memory_order_relaxed) + min_interval_ns_) return false;
  const std::size_t bytes = static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height);
  if (f.data == nullptr || f.width <= 0 || f.height <= 0 || bytes > buffer_.size()) return false;
  std::unique_lock lock(frame_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || has_pending_) return false;  // the worker is busy: skip this one
  // Every step-th pixel of every step-th row, no narrower than the view: for a 1280 px
  // frame the delivery thread reads half the rows and writes a quarter of the frame, and
  // the worker's area resize does the rest, below the pipeline's priority.
  const int step = std::max(1, f.width / max_width_);
  const int w = (f.width + step - 1) / step;
  const int h = (f.height + step - 1) / step;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = f.data + static_cast<std::size_t>(y) *
                                           static_cast<std::size_t>(step) *
                                           static_cast<std::size_t>(f.width);
    std::uint8_t* dst = buffer_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    if (step == 1) {
      std::memcpy(dst, src, static_cast<std::size_t>(w));
    } else {
      for (int x = 0; x < w; ++x)
        dst[x] = src[static_cast<std::size_t>(x) * static_cast<std::size_t>(step)];
    }
  }
  pending_ = f;
  pending_.data = buffer_.data();
  pending_.width = w;
  pending_.height = h;
  pending_step_ = step;
  has_pending_ = true;
  last_copy_ns_.store(now_ns, std::memory_order_relaxed);
  lock.unlock();
  frame_ready_.notify_one();
  return true;
}

void CameraView::on_features(const OverlayPoints& p) noexcept {
  std::unique_lock lock(overlay_mutex_, std::try_to_lock);
  if (lock.owns_lock()) overlay_ = p;
}

std::shared_ptr<const CameraImage> CameraView::latest(std::uint64_t now_ns) {
  watched_until_ns_.store(now_ns + kWatchNs, std::memory_order_relaxed);
  std::lock_guard lock(image_mutex_);
  return image_;
}

std::shared_ptr<const CameraImage> CameraView::next_after(std::uint64_t after_id,
                                                          std::chrono::milliseconds timeout) {
  // Frames are copied for this client only while it waits: a page that asks twice a
  // second gets two pictures encoded a second, not the view's ten.
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(image_mutex_);
  if (image_ && image_->id > after_id) return image_;
  waiting_.fetch_add(1, std::memory_order_relaxed);
  image_ready_.wait_until(lock, now + timeout, [&] { return image_ && image_->id > after_id; });
  waiting_.fetch_sub(1, std::memory_order_relaxed);
  return image_;
}

void CameraView::run() {
  // Encoding is a luxury of the page: below everything else (background_thread.hpp).
  lower_this_thread();
  std::unique_lock lock(frame_mutex_);
  for (;;) {
    frame_ready_.wait(lock, [this] { return stop_ || has_pending_; });
    if (stop_) return;
    const FrameView f = pending_;
    const int step = pending_step_;
    lock.unlock();  // the buffer stays ours until has_pending_ is cleared
    OverlayPoints p;
    {
      std::lock_guard overlay(overlay_mutex_);
      p = overlay_;
    }
    try {
      encode(f, p, step);
    } catch (const std::exception&) {
      // An encoder failure loses one picture of a view; the next frame tries again.
    }
    lock.lock();
    has_pending_ = false;
  }
}

void CameraView::encode(const FrameView& f, const OverlayPoints& p, int step) {
  const cv::Mat gray(f.height, f.width, CV_8UC1, const_cast<std::uint8_t*>(f.data));
  const double resize = f.width > max_width_ ? static_cast<double>(max_width_) / f.width : 1.0;
  cv::Mat small;
  if (resize < 1.0) {
    cv::resize(gray, small, cv::Size(), resize, resize, cv::INTER_AREA);
  } else {
    small = gray;
  }
  const double scale = resize / step;  // sensor pixels to the view's
  cv::Mat color;
  cv::cvtColor(small, color, cv::COLOR_GRAY2BGR);
  const auto at = [&](double u, double v) {
    return cv::Point(static_cast<int>((u - f.roi_x) * scale),
                     static_cast<int>((v - f.roi_y) * scale));
  };
  const int thick = std::max(1, static_cast<int>(std::lround(2 * std::max(scale, 0.5))));
  if (p.target_valid) {
    const int r =
        std::max(6, static_cast<int>(static_cast<double>(p.target_radius_px) * scale) + 3);
    cv::circle(color, at(p.target_u, p.target_v), r, cv::Scalar(80, 220, 80), thick, cv::LINE_AA);
  }
  if (p.tip_valid) {
    const cv::Point c = at(p.tip_u, p.tip_v);
    cv::drawMarker(color, c, cv::Scalar(60, 90, 255), cv::MARKER_CROSS, 14, thick, cv::LINE_AA);
  }
  auto image = std::make_shared<CameraImage>();
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", color, jpeg, {cv::IMWRITE_JPEG_QUALITY, 75});
  image->jpeg.assign(jpeg.begin(), jpeg.end());
  image->id = encoded_.load() + 1;
  image->frame_seq = f.seq;
  image->width = color.cols;
  image->height = color.rows;
  {
    std::lock_guard lock(image_mutex_);
    image_ = std::move(image);
    encoded_.fetch_add(1);
  }
  image_ready_.notify_all();
}

}  // namespace tweezers::monitor
