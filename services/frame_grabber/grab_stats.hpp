#pragma once
// What --stats prints when the grabber stops: frames per second, CPU per frame (every
// thread of the process: Aravis's stream thread, Fast DDS's), the latency from the
// source having a frame (an Aravis buffer complete) to the Frame published, and losses.
// Samples are stored in room reserved at start-up.
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <vector>

#include "common/stats.hpp"

namespace tweezers::frame_grabber {

class GrabStats {
 public:
  explicit GrabStats(std::size_t capacity) {
    latency_us_.reserve(capacity);
    clock_us_.reserve(capacity);
  }

  void start(std::uint64_t now_ns) noexcept {
    start_ns_ = now_ns;
    start_cpu_us_ = cpu_us();
  }
  void published(std::uint64_t ready_ns, std::uint64_t published_ns) noexcept {
    ++frames_;
    if (ready_ns != 0 && published_ns >= ready_ns && latency_us_.size() < latency_us_.capacity())
      latency_us_.push_back(static_cast<double>(published_ns - ready_ns) / 1e3);
  }

  // A camera whose clock is CLOCK_REALTIME (Aravis's fake camera) gives the mapping's
  // error against the truth: the mapped exposure start minus the camera stamp read on
  // the host's CLOCK_REALTIME and moved to the time base.
  void clock_sample(std::uint64_t mapped_ns, std::uint64_t camera_ns, std::uint64_t now_ns,
                    std::uint64_t now_realtime_ns) noexcept {
    if (camera_ns == 0 || clock_us_.size() >= clock_us_.capacity()) return;
    const auto truth = static_cast<double>(camera_ns) - static_cast<double>(now_realtime_ns) +
                       static_cast<double>(now_ns);
    clock_us_.push_back((static_cast<double>(mapped_ns) - truth) / 1e3);
  }

  // One line of JSON.
  void print(std::FILE* out, std::uint64_t now_ns, std::uint64_t lost, std::uint64_t incomplete,
             std::uint64_t dropped) const {
    const double s = static_cast<double>(now_ns - start_ns_) / 1e9;
    const double cpu = static_cast<double>(cpu_us() - start_cpu_us_);
    const common::Summary l = common::summarize(latency_us_);
    const common::Summary c = common::summarize(clock_us_);
    std::fprintf(out,
                 "{\"frames\": %llu, \"seconds\": %.3f, \"fps\": %.1f, \"cpu_us_per_frame\": %.1f, "
                 "\"ready_to_published_us\": {\"count\": %zu, \"p50\": %.1f, \"p99\": %.1f, "
                 "\"max\": %.1f}, \"lost_frames\": %llu, \"incomplete\": %llu, \"dropped\": %llu, "
                 "\"clock_error_if_camera_is_realtime_us\": {\"count\": %zu, \"p50\": %.1f, "
                 "\"p99\": %.1f, \"min\": %.1f}}\n",
                 static_cast<unsigned long long>(frames_), s, s > 0 ? frames_ / s : 0.0,
                 frames_ > 0 ? cpu / static_cast<double>(frames_) : 0.0, l.count, l.p50, l.p99,
                 l.max, static_cast<unsigned long long>(lost),
                 static_cast<unsigned long long>(incomplete),
                 static_cast<unsigned long long>(dropped), c.count, c.p50, c.p99, c.min);
    std::fflush(out);
  }

 private:
  static std::uint64_t cpu_us() noexcept {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto us = [](const timeval& t) {
      return static_cast<std::uint64_t>(t.tv_sec) * 1'000'000ULL +
             static_cast<std::uint64_t>(t.tv_usec);
    };
    return us(u.ru_utime) + us(u.ru_stime);
  }
  std::vector<double> latency_us_;
  std::vector<double> clock_us_;
  std::uint64_t frames_ = 0;
  std::uint64_t start_ns_ = 0;
  std::uint64_t start_cpu_us_ = 0;
};

}  // namespace tweezers::frame_grabber
