tweezers_add_fuzzer(NAME fuzz_tracker_image SOURCES fuzz_tracker_image.cpp
  LIBS tweezers_tracker_offline tweezers_tracker tweezers_common
  SYSTEM opencv_imgcodecs opencv_imgproc opencv_videoio opencv_core yaml-cpp
  DEFINES TWEEZERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # A header may claim up to OpenCV's default 2^30 pixels, which decodes into more than
  # libFuzzer's malloc limit: a finding about OpenCV's limit, not a bug to rediscover on
  # every run (the tracker tool refuses such headers itself). 16 Mpx is 12x the tracker's
  # largest frame.
  ENV OPENCV_IO_MAX_IMAGE_PIXELS=16777216)
