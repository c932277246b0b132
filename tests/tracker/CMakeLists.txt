tweezers_add_test(NAME test_tracker_accuracy SOURCES test_tracker_accuracy.cpp
  DEPS tweezers::tracker tweezers::sim_render LABELS unit)
tweezers_add_test(NAME test_tracker_tracking SOURCES test_tracker_tracking.cpp
  DEPS tweezers::tracker tweezers::sim_render LABELS unit)
tweezers_add_test(NAME test_tracker_config SOURCES test_tracker_config.cpp
  DEPS tweezers::tracker LABELS unit)
