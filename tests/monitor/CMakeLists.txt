tweezers_add_test(NAME test_monitor_stats SOURCES test_monitor_stats.cpp
  DEPS tweezers::monitor LABELS unit)
tweezers_add_test(NAME test_monitor_metrics SOURCES test_monitor_metrics.cpp
  DEPS tweezers::monitor LABELS unit)
