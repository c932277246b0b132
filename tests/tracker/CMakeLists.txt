tweezers_add_test(NAME test_tracker_accuracy SOURCES test_tracker_accuracy.cpp
  DEPS tweezers::tracker tweezers::sim_render LABELS unit)
