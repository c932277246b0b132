#include "bench/tracker/visp_dot2.hpp"

#include <visp3/blob/vpDot2.h>
#include <visp3/core/vpImage.h>
#include <list>

namespace tweezers::bench {

struct VispDot2::Impl {
  vpDot2 dot;
};

namespace {
// Wraps the caller's bytes without a copy: ViSP reads the same pixels as the tracker.
vpImage<unsigned char> wrap(const std::uint8_t* pixels, int width, int height) {
  return vpImage<unsigned char>(const_cast<unsigned char*>(pixels),
                                static_cast<unsigned int>(height), static_cast<unsigned int>(width),
                                false);
}
}  // namespace

VispDot2::VispDot2() : impl_(std::make_unique<Impl>()) {
  impl_->dot.setGraphics(false);
  impl_->dot.setComputeMoments(false);
}
VispDot2::~VispDot2() = default;

bool VispDot2::init(const std::uint8_t* pixels, int width, int height, double u, double v,
                    int grey_min, int grey_max) {
  try {
    const vpImage<unsigned char> img = wrap(pixels, width, height);
    impl_->dot.initTracking(img, vpImagePoint(v, u), static_cast<unsigned int>(grey_min),
                            static_cast<unsigned int>(grey_max));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool VispDot2::track(const std::uint8_t* pixels, int width, int height, double& u, double& v) {
  try {
    const vpImage<unsigned char> img = wrap(pixels, width, height);
    impl_->dot.track(img);
    const vpImagePoint cog = impl_->dot.getCog();
    u = cog.get_u();
    v = cog.get_v();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool VispDot2::search(const std::uint8_t* pixels, int width, int height, double& u, double& v) {
  try {
    const vpImage<unsigned char> img = wrap(pixels, width, height);
    std::list<vpDot2> dots;
    impl_->dot.searchDotsInArea(img, 0, 0, static_cast<unsigned int>(width),
                                static_cast<unsigned int>(height), dots);
    if (dots.empty()) return false;
    const vpImagePoint cog = dots.front().getCog();
    u = cog.get_u();
    v = cog.get_v();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

double VispDot2::size_precision() const {
  return impl_->dot.getSizePrecision();
}

}  // namespace tweezers::bench
