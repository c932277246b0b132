tweezers_add_test(NAME test_frame_grabber SOURCES test_frame_grabber.cpp
  DEPS tweezers::frame_grabber opencv_imgproc opencv_imgcodecs opencv_videoio LABELS unit)
