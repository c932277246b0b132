#pragma once
// Writing rendered frames to disk for offline tools (tweezers-sim render --out FILE.png).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace tweezers::sim_render {

class ImageWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a width x height mono8 image (stride == width) as PNG or PGM, chosen by the
// path's extension (.png, .pgm). Throws ImageWriteError naming the path and the reason:
// unknown extension, buffer too small, bad size, or the file could not be written.
void write_image(const std::string& path, std::span<const std::uint8_t> pixels, int width,
                 int height);

// The same, for callers that want PNG whatever the name says nothing about: requires
// the path to end in .png.
void write_png(const std::string& path, std::span<const std::uint8_t> pixels, int width,
               int height);

}  // namespace tweezers::sim_render
