#pragma once
// The frame grabber's configuration (config/services/frame_grabber.yaml), validated once.
#include <memory>
#include <string>

#include "common/config.hpp"
#include "services/frame_grabber/aravis_settings.hpp"
#include "services/frame_grabber/frame_source.hpp"

namespace tweezers::frame_grabber {

enum class SourceType { kCamera, kVideo, kImages, kAravis };

struct SourceConfig {
  SourceType type = SourceType::kImages;
  // camera: index or device path; video: file; images: folder or glob; aravis: a camera
  // id as --list shows it ("Basler-21234567", an IP address) or "any" (the first found)
  std::string location;
  bool loop = false;  // video / images: start over at the end
  Roi roi;
  AravisSettings aravis;  // aravis only
  // aravis only, copied from FrameGrabberConfig: the camera is set to them
  double rate_hz = 0.0;
  std::uint32_t exposure_us = 0;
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

// Opens the configured source; throws SourceError naming what could not be opened (an
// aravis source refused by the camera names the feature, the value and its range).
std::unique_ptr<FrameSource> make_source(const SourceConfig& config);

}  // namespace tweezers::frame_grabber
