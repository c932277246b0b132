tweezers_add_test(NAME test_tracker_accuracy SOURCES test_tracker_accuracy.cpp
  DEPS tweezers::tracker tweezers::sim_render LABELS unit)
tweezers_add_test(NAME test_tracker_tracking SOURCES test_tracker_tracking.cpp
  DEPS tweezers::tracker tweezers::sim_render tweezers::test_alloc_counter LABELS unit)
tweezers_add_test(NAME test_tracker_config SOURCES test_tracker_config.cpp
  DEPS tweezers::tracker LABELS unit)
tweezers_add_test(NAME test_tracker_offline SOURCES test_tracker_offline.cpp
  DEPS tweezers::tracker_offline tweezers::sim_render opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio
  LABELS unit ci_required)
# The executable under test must be built with the test.
add_dependencies(test_tracker_offline tweezers-tracker)
tweezers_add_test(NAME test_tracker_node DDS SOURCES test_tracker_node.cpp
  DEPS tweezers::runtime LABELS integration ci_required TIMEOUT 60)
add_dependencies(test_tracker_node tweezers-tracker tweezers-frame-grabber)
# The independent frame source (not the sim's renderer), for the tests and bench/tracker.
add_library(tweezers_tracker_test_frames STATIC independent_frames.cpp)
target_include_directories(tweezers_tracker_test_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(tweezers_tracker_test_frames PUBLIC cxx_std_20)
target_link_libraries(tweezers_tracker_test_frames PRIVATE tweezers_warnings)
tweezers_add_test(NAME test_tracker_independent SOURCES test_tracker_independent.cpp
  DEPS tweezers::tracker tweezers_tracker_test_frames LABELS unit TIMEOUT 300)
tweezers_add_test(NAME test_tracker_filter SOURCES test_tracker_filter.cpp
  DEPS tweezers::tracker LABELS unit)
tweezers_add_test(NAME test_tracker_thin_tips SOURCES test_tracker_thin_tips.cpp
  DEPS tweezers::tracker tweezers_tracker_test_frames LABELS unit TIMEOUT 300)
tweezers_add_test(NAME test_tracker_scan_grid SOURCES test_tracker_scan_grid.cpp
  DEPS tweezers::tracker LABELS unit)
