#pragma once
// The bounded hand-off between Fast DDS's delivery thread, which copies each camera frame
// out of its data-sharing loan at once (box-averaged to the video's size on the way), and
// the video thread, which draws and encodes. Slots are allocated and touched once; with
// none free a frame is dropped and counted, never waited for, so the pipeline's frame
// writer never waits on the runner.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "services/trials/frame_overlay.hpp"

namespace tweezers::trials {

struct FrameSlot {
  std::uint64_t trial_id = 0;
  std::uint64_t frame_seq = 0;
  std::uint64_t exposure_ns = 0;  // Trace.exposure_ns: the image clock in lockstep
  std::uint64_t arrived_ns = 0;   // monotonic, when it was copied
  int width = 0;                  // of the stored image
  int height = 0;
  Placement place;                   // the stored image on the sensor
  std::vector<std::uint8_t> pixels;  // mono8, stride == width; capacity fixed at start-up
};

class FrameQueue {
 public:
  FrameQueue(std::size_t slots, std::size_t slot_bytes);

  // A free slot, or nullptr (counted as a drop) when every slot is taken.
  FrameSlot* acquire() noexcept;
  // Gives back an acquired slot unused.
  void abandon(FrameSlot* slot) noexcept;
  void commit(FrameSlot* slot) noexcept;
  // The oldest committed slot, waiting up to timeout; nullptr if none came.
  FrameSlot* pop(std::chrono::milliseconds timeout) noexcept;
  void release(FrameSlot* slot) noexcept;

  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::size_t peak_in_use() const;
  std::size_t slot_bytes() const noexcept { return slot_bytes_; }

 private:
  std::vector<FrameSlot> slots_;
  std::vector<FrameSlot*> free_;
  std::vector<FrameSlot*> ring_;  // committed, FIFO; capacity = every slot
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::size_t slot_bytes_;
  std::size_t peak_ = 0;
  std::atomic<std::uint64_t> dropped_{0};
  mutable std::mutex mutex_;
  std::condition_variable ready_;
};

// The smallest integer factor that brings width down to max_width or less and the image
// into max_bytes.
int downscale_factor(int width, int height, int max_width, std::size_t max_bytes) noexcept;

// Box-averages a mono8 image (stride bytes a row) by `factor` in both directions into dst
// (stride out_width); the last partial rows and columns are left out. False, with dst
// untouched, when dst_bytes is too small or an argument is not positive.
bool downscale_mono8(const std::uint8_t* src, int width, int height, int stride, int factor,
                     std::uint8_t* dst, std::size_t dst_bytes, int& out_width,
                     int& out_height) noexcept;

}  // namespace tweezers::trials
