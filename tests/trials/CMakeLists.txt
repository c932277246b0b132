tweezers_add_test(NAME test_trials_stats SOURCES test_outcome_stats.cpp test_plot.cpp
  test_cycle_stats.cpp test_floor_priority.cpp test_restarts.cpp test_seed_list.cpp
  DEPS tweezers::trials opencv_imgcodecs LABELS unit)
tweezers_add_test(NAME test_trials_progress SOURCES test_progress.cpp
  DEPS tweezers::trials LABELS unit)
# ci_required: CI's machine has python3-matplotlib (scripts/setup.sh), so a skip is a fault.
tweezers_add_test(NAME test_trials_figures SOURCES test_figures.cpp
  DEPS tweezers::trials LABELS integration ci_required)
tweezers_add_test(NAME test_trials_video SOURCES test_trials_video.cpp
  DEPS tweezers::trials_video opencv_imgproc opencv_imgcodecs opencv_videoio LABELS unit)
tweezers_add_test(NAME test_trials_readiness SOURCES test_readiness.cpp
  DEPS tweezers::trials LABELS unit)
tweezers_add_test(NAME test_trials_options SOURCES test_options.cpp test_diagnostics_tally.cpp
  test_run_output.cpp DEPS tweezers::trials LABELS unit)
tweezers_add_test(NAME test_trials_trace SOURCES test_trace_writer.cpp test_truth_frames.cpp
  test_timer_floor.cpp DEPS tweezers::trials_node LABELS unit)
tweezers_add_test(NAME test_trials_runner DDS SOURCES test_runner.cpp
  DEPS tweezers::trials_node LABELS integration TIMEOUT 120)
