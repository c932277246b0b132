// tweezers-tracker: the tracker node (camera/frame -> vision/features), or offline over
// image files / a video with --image / --video.
#include "runtime/shutdown.hpp"
#include "services/tracker/component.hpp"

int main(int argc, char** argv) {
  tweezers::runtime::ShutdownSignal shutdown;  // first, before any thread starts
  return tweezers::tracker::tracker_component(argc, argv, shutdown);
}
