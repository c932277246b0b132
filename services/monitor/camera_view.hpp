#pragma once
// The dashboard's camera view: at most max_fps frames a second, and only while someone
// is looking (a client waits for the next picture, or asked for the latest within the
// last few seconds), the delivery thread
// copies a decimated frame (every n-th pixel, no narrower than the view) out of its
// loan into a buffer allocated at start-up and hands it to this object's own thread
// (nice 19), which resizes it to the view, draws the tracked target and tip over it
// and encodes one JPEG that every client shares, whatever their number. The delivery thread never
// waits: when the worker is still busy with the previous frame, the new one is skipped.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tweezers::monitor {

// A frame as the delivery thread sees it (camera/frame: mono8, stride == width, the ROI's
// origin on the sensor).
struct FrameView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int roi_x = 0;
  int roi_y = 0;
  std::uint64_t seq = 0;
};

// vision/features' two points in full-sensor pixels.
struct OverlayPoints {
  bool target_valid = false;
  double target_u = 0.0, target_v = 0.0;
  float target_radius_px = 0.0f;
  bool tip_valid = false;
  double tip_u = 0.0, tip_v = 0.0;
  std::uint64_t frame_seq = 0;
};

struct CameraImage {
  std::string jpeg;      // empty: no frame yet
  std::uint64_t id = 0;  // 1, 2, ... in encoding order
  std::uint64_t frame_seq = 0;
  int width = 0, height = 0;  // of the JPEG
};

class CameraView {
 public:
  // max_bytes: the largest frame (msgs::FRAME_MAX_BYTES); max_width: the JPEG's width cap.
  CameraView(std::size_t max_bytes, double max_fps, int max_width);
  ~CameraView();
  CameraView(const CameraView&) = delete;
  CameraView& operator=(const CameraView&) = delete;

  // Delivery thread: one clock read and one atomic unless a copy is due. True if copied.
  bool offer(const FrameView& f, std::uint64_t now_ns) noexcept;
  void on_features(const OverlayPoints& p) noexcept;

  // The latest JPEG (shared, never copied); counts as someone looking at now_ns.
  std::shared_ptr<const CameraImage> latest(std::uint64_t now_ns);
  // The same, once there is one newer than image after_id, or the latest (maybe null)
  // when timeout passes first: a client asks for the next picture and gets it when it
  // is there. Frames are copied for it only while it waits, so a client's own pace
  // (the page's 1-10 fps) is the encoder's, up to max_fps.
  std::shared_ptr<const CameraImage> next_after(std::uint64_t after_id,
                                                std::chrono::milliseconds timeout);
  std::uint64_t frames_encoded() const noexcept { return encoded_.load(); }

 private:
  void run();
  void encode(const FrameView& f, const OverlayPoints& p, int step);

  const std::uint64_t min_interval_ns_;
  const int max_width_;
  std::atomic<std::uint64_t> last_copy_ns_{0};
  std::atomic<std::uint64_t> watched_until_ns_{0};  // latest() keeps frames coming till then
  std::atomic<int> waiting_{0};                     // next_after() callers waiting now
  std::atomic<std::uint64_t> encoded_{0};

  std::mutex frame_mutex_;  // try-locked by the delivery thread
  std::condition_variable frame_ready_;
  std::vector<std::uint8_t> buffer_;  // allocated once
  FrameView pending_;                 // data points into buffer_: decimated by pending_step_
  int pending_step_ = 1;
  bool has_pending_ = false;
  bool stop_ = false;

  std::mutex overlay_mutex_;
  OverlayPoints overlay_;

  std::mutex image_mutex_;
  std::condition_variable image_ready_;
  std::shared_ptr<const CameraImage> image_;
  std::thread thread_;
};

}  // namespace tweezers::monitor
