tweezers_add_test(NAME test_frame_grabber SOURCES test_frame_grabber.cpp
  DEPS tweezers::frame_grabber opencv_imgproc opencv_imgcodecs opencv_videoio LABELS unit)
tweezers_add_test(NAME test_camera_parts SOURCES test_camera_parts.cpp
  DEPS tweezers::frame_grabber LABELS unit)
# Against Aravis's fake GigE Vision camera (aravis-tools), started by the test; it skips,
# naming what is missing, without the fake camera or an Aravis build.
tweezers_add_test(NAME test_aravis_fake_camera DDS SOURCES test_aravis_fake_camera.cpp
  DEPS tweezers::frame_grabber tweezers::runtime LABELS integration TIMEOUT 240)
add_dependencies(test_aravis_fake_camera tweezers-frame-grabber tweezers-tracker)
