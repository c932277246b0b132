// tweezers-frame-grabber: a camera (GigE Vision / USB3 Vision through Aravis, or V4L2), a
// video or an image sequence -> camera/frame (services/frame_grabber/component.hpp).
#include "runtime/shutdown.hpp"
#include "services/frame_grabber/component.hpp"

int main(int argc, char** argv) {
  tweezers::runtime::ShutdownSignal shutdown;  // first, before any thread starts
  return tweezers::frame_grabber::frame_grabber_component(argc, argv, shutdown);
}
