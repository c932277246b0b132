#include "services/trials/frame_queue.hpp"

#include <algorithm>
#include <cstring>

namespace tweezers::trials {

FrameQueue::FrameQueue(std::size_t slots, std::size_t slot_bytes)
    : slots_(slots), ring_(slots, nullptr), slot_bytes_(slot_bytes) {
  free_.reserve(slots);
  for (FrameSlot& s : slots_) {
    // Touched now, so the delivery thread's first copy into a slot takes no page faults.
    s.pixels.assign(slot_bytes, 0);
    free_.push_back(&s);
  }
}

FrameSlot* FrameQueue::acquire() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return nullptr;
  }
  FrameSlot* s = free_.back();
  free_.pop_back();
  peak_ = std::max(peak_, slots_.size() - free_.size());
  return s;
}

void FrameQueue::abandon(FrameSlot* slot) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(slot);
}

void FrameQueue::commit(FrameSlot* slot) noexcept {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ring_[(head_ + count_) % ring_.size()] = slot;
    ++count_;
  }
  ready_.notify_one();
}

FrameSlot* FrameQueue::pop(std::chrono::milliseconds timeout) noexcept {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [this] { return count_ > 0; })) return nullptr;
  FrameSlot* s = ring_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  return s;
}

void FrameQueue::release(FrameSlot* slot) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(slot);
}

std::size_t FrameQueue::peak_in_use() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_;
}

int downscale_factor(int width, int height, int max_width, std::size_t max_bytes) noexcept {
  if (width <= 0 || height <= 0 || max_width <= 0) return 1;
  int f = std::max(1, (width + max_width - 1) / max_width);
  while (f < width &&
         f<height&& static_cast<std::size_t>(width / f) * static_cast<std::size_t>(height / f)>
             max_bytes) {
    ++f;
  }
  return f;
}

bool downscale_mono8(const std::uint8_t* src, int width, int height, int stride, int factor,
                     std::uint8_t* dst, std::size_t dst_bytes, int& out_width,
                     int& out_height) noexcept {
  if (src == nullptr || dst == nullptr || width <= 0 || height <= 0 || factor <= 0 ||
      stride < width) {
    return false;
  }
  const int w = width / factor, h = height / factor;
  if (w == 0 || h == 0 || static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > dst_bytes)
    return false;
  out_width = w;
  out_height = h;
  if (factor == 1) {
    for (int y = 0; y < h; ++y)
      std::memcpy(dst + y * w, src + y * stride, static_cast<std::size_t>(w));
    return true;
  }
  if (factor == 2) {
    // The sensor's usual case, in a loop the compiler vectorises (the general one below
    // is several times slower, too slow for a copy made in the delivery thread).
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* r0 = src + static_cast<std::size_t>(2 * y) * stride;
      const std::uint8_t* r1 = r0 + stride;
      std::uint8_t* out = dst + static_cast<std::size_t>(y) * w;
      for (int x = 0; x < w; ++x) {
        // A pixel pair as one 16-bit load: no stride-2 byte access, which defeats it.
        std::uint16_t a = 0, b = 0;
        std::memcpy(&a, r0 + 2 * x, 2);
        std::memcpy(&b, r1 + 2 * x, 2);
        const unsigned sum = (a & 0xffu) + (a >> 8u) + (b & 0xffu) + (b >> 8u);
        out[x] = static_cast<std::uint8_t>((sum + 2u) >> 2u);
      }
    }
    return true;
  }
  const unsigned area = static_cast<unsigned>(factor * factor);
  // Column sums of one output row, a chunk of columns at a time: no allocation per frame.
  constexpr int kChunk = 1024;
  unsigned sums[kChunk];
  for (int y = 0; y < h; ++y) {
    for (int x0 = 0; x0 < w; x0 += kChunk) {
      const int n = std::min(kChunk, w - x0);
      std::fill(sums, sums + n, 0u);
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* row = src + static_cast<std::size_t>(y * factor + dy) * stride;
        for (int x = 0; x < n; ++x) {
          const std::uint8_t* p = row + (x0 + x) * factor;
          for (int dx = 0; dx < factor; ++dx) sums[x] += p[dx];
        }
      }
      std::uint8_t* out = dst + static_cast<std::size_t>(y) * w + x0;
      for (int x = 0; x < n; ++x) out[x] = static_cast<std::uint8_t>((sums[x] + area / 2) / area);
    }
  }
  return true;
}

}  // namespace tweezers::trials
