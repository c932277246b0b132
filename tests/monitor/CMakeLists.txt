tweezers_add_test(NAME test_monitor_stats SOURCES test_monitor_stats.cpp test_liveliness_log.cpp
  DEPS tweezers::monitor LABELS unit)
tweezers_add_test(NAME test_monitor_metrics SOURCES test_monitor_metrics.cpp
  DEPS tweezers::monitor LABELS unit)

# A small publisher process for the integration test (not installed).
add_executable(monitor_test_publisher test_publisher.cpp)
target_link_libraries(monitor_test_publisher PRIVATE tweezers::runtime tweezers_warnings)
set_target_properties(monitor_test_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

tweezers_add_test(NAME test_monitor_pipeline DDS SOURCES test_monitor_pipeline.cpp
  DEPS tweezers::common LABELS integration TIMEOUT 120)
target_compile_definitions(test_monitor_pipeline PRIVATE
  MONITOR_TEST_PUBLISHER="$<TARGET_FILE:monitor_test_publisher>")
add_dependencies(test_monitor_pipeline monitor_test_publisher tweezers-monitor)
