// libFuzzer target for the tracker's offline image input (services/tracker/offline.cpp,
// process_encoded): any bytes must be refused with an error naming why, or decode (OpenCV's
// PNG/PGM/... decoders) into an image the tracker either refuses by status or processes,
// without a crash, leak or undefined behaviour. Each input runs twice through a fresh
// tracker with the committed configuration: acquisition, then tracking from that state.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>

#include "services/tracker/config.hpp"
#include "services/tracker/offline.hpp"
#include "services/tracker/tracker.hpp"

namespace t = tweezers::tracker;

static std::optional<t::TrackerConfig> config;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  config = t::load_tracker_config(TWEEZERS_SOURCE_DIR "/config/services/tracker.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  t::Tracker tracker(*config);
  for (int i = 0; i < 2; ++i) {
    t::OfflineFrame frame;
    frame.stamp_ns = static_cast<std::uint64_t>(i) * 2'000'000;
    t::process_encoded(tracker, std::span<const std::uint8_t>(data, size), 500, frame);
    // Exactly one of: processed, or refused with a reason.
    if (frame.ok == !frame.error.empty()) __builtin_trap();
    if (frame.ok && (frame.width <= 0 || frame.height <= 0)) __builtin_trap();
    if (!t::to_json(frame).empty() && t::to_text(frame).empty()) __builtin_trap();
  }
  return 0;
}
