# Camera sources (DDS-free) and the node that publishes them on camera/frame.
tweezers_add_library(NAME frame_grabber
  SOURCES convert.cpp opencv_sources.cpp config.cpp
  PUBLIC_DEPS tweezers::common opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_videoio)
# The sources' header exposes cv::VideoCapture.
target_link_libraries(tweezers_frame_grabber PUBLIC opencv_videoio)

tweezers_add_executable(NAME tweezers-frame-grabber
  SOURCES main.cpp
  DEPS tweezers::frame_grabber tweezers::runtime)
