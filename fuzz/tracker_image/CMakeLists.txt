tweezers_add_fuzzer(NAME fuzz_tracker_image SOURCES fuzz_tracker_image.cpp
  LIBS tweezers_tracker_offline tweezers_tracker tweezers_common
  SYSTEM opencv_imgcodecs opencv_imgproc opencv_videoio opencv_core yaml-cpp
  DEFINES TWEEZERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
