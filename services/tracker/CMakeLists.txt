# The DDS-free algorithm library: plain images in, plain features out.
tweezers_add_library(NAME tracker
  SOURCES config.cpp acquisition.cpp scan_grid.cpp fit.cpp target.cpp tip.cpp marker.cpp filter.cpp track.cpp
          tracker.cpp
  PUBLIC_DEPS tweezers::common)

# Offline runs over image files and videos (OpenCV decodes them).
tweezers_add_library(NAME tracker_offline
  SOURCES offline.cpp
  PUBLIC_DEPS tweezers::tracker
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)

# The node and its command line as a component (component.hpp): tweezers-tracker runs it
# alone, tweezers-container beside others in one process.
tweezers_add_library(NAME tracker_component
  SOURCES node.cpp component.cpp
  PUBLIC_DEPS tweezers::tracker tweezers::tracker_offline tweezers::runtime)

tweezers_add_executable(NAME tweezers-tracker SOURCES main.cpp DEPS tweezers::tracker_component)
