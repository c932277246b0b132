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

tweezers_add_executable(NAME tweezers-tracker
  SOURCES main.cpp node.cpp
  DEPS tweezers::tracker tweezers::tracker_offline tweezers::runtime)
