#pragma once
// ViSP's vpDot2 behind a plain interface: ViSP 3.5's headers do not compile as C++20
// (template-id constructors), so only visp_dot2.cpp includes them, built as C++17.
#include <cstdint>
#include <memory>

namespace tweezers::bench {

class VispDot2 {
 public:
  VispDot2();
  ~VispDot2();
  // Starts tracking the blob of grey levels [grey_min, grey_max] around (u, v).
  bool init(const std::uint8_t* pixels, int width, int height, double u, double v, int grey_min,
            int grey_max);
  // Tracks into the next frame; false when vpDot2 lost the blob.
  bool track(const std::uint8_t* pixels, int width, int height, double& u, double& v);
  // Searches the whole frame for blobs like the initialised one; false when none.
  bool search(const std::uint8_t* pixels, int width, int height, double& u, double& v);
  // How much smaller than the initialised blob a found one may be (vpDot2's size
  // precision: a found blob's width and height are at least this fraction of it);
  // searchDotsInArea derives its search grid from the initialised blob's size.
  double size_precision() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tweezers::bench
