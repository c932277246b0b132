#pragma once
// The frame grabber's configuration (config/services/frame_grabber.yaml), validated once.
#include <memory>
#include <string>

#include "common/config.hpp"
#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

enum class SourceType { kCamera, kVideo, kImages };

struct SourceConfig {
  SourceType type = SourceType::kImages;
  std::string location;  // camera: index or device path; video: file; images: folder or glob
  bool loop = false;     // video / images: start over at the end
  Roi roi;
};

struct FrameGrabberConfig {
  SourceConfig source;
  double rate_hz = 1000.0;        // 0 = as fast as the source delivers
  std::uint32_t exposure_us = 0;  // reported in Frame.exposure_us (0 = unknown)
  bool stop_at_end = true;        // exit when a video or a sequence ends
};

// Throws common::ConfigError naming file, line and key. Relative paths are resolved
// against the configuration file's folder.
FrameGrabberConfig parse_frame_grabber_config(const common::ConfigMap& root);
FrameGrabberConfig load_frame_grabber_config(const std::string& path);

SourceType parse_source_type(const std::string& text);  // throws std::invalid_argument

// Opens the configured source; throws SourceError naming what could not be opened.
std::unique_ptr<FrameSource> make_source(const SourceConfig& config);

}  // namespace tweezers::frame_grabber
