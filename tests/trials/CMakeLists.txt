tweezers_add_test(NAME test_trials_stats SOURCES test_outcome_stats.cpp test_plot.cpp
  test_cycle_stats.cpp test_floor_priority.cpp test_seed_list.cpp
  DEPS tweezers::trials opencv_imgcodecs LABELS unit)
