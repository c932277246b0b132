tweezers_add_test(NAME test_monitor_stats SOURCES test_monitor_stats.cpp test_liveliness_log.cpp
  DEPS tweezers::monitor LABELS unit)
tweezers_add_test(NAME test_miss_attribution SOURCES test_miss_attribution.cpp
  DEPS tweezers::monitor LABELS unit)
tweezers_add_test(NAME test_stall_witness SOURCES test_stall_witness.cpp
  DEPS tweezers::monitor LABELS unit)
tweezers_add_test(NAME test_monitor_metrics SOURCES test_monitor_metrics.cpp
  DEPS tweezers::monitor nlohmann_json::nlohmann_json LABELS unit)

# A small publisher process for the integration test (not installed).
add_executable(monitor_test_publisher test_publisher.cpp)
target_link_libraries(monitor_test_publisher PRIVATE tweezers::runtime tweezers_warnings)
set_target_properties(monitor_test_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

tweezers_add_test(NAME test_monitor_pipeline DDS SOURCES test_monitor_pipeline.cpp
  DEPS tweezers::common nlohmann_json::nlohmann_json LABELS integration TIMEOUT 120)
target_compile_definitions(test_monitor_pipeline PRIVATE
  MONITOR_TEST_PUBLISHER="$<TARGET_FILE:monitor_test_publisher>")
add_dependencies(test_monitor_pipeline monitor_test_publisher tweezers-monitor)

# The dashboard's state, camera view and HTTP server (real sockets on 127.0.0.1).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
tweezers_add_test(NAME test_monitor_web SOURCES test_monitor_web.cpp
  DEPS tweezers::monitor PkgConfig::CPPHTTPLIB opencv_core opencv_imgcodecs
       nlohmann_json::nlohmann_json LABELS unit)

# The dashboard in headless Chromium against a running sim pipeline; the screenshot is
# kept in the build tree (test-artifacts/dashboard.png).
tweezers_add_test(NAME test_dashboard_browser DDS SOURCES test_dashboard_browser.cpp
  DEPS tweezers::common PkgConfig::CPPHTTPLIB nlohmann_json::nlohmann_json LABELS integration
  TIMEOUT 240)
target_compile_definitions(test_dashboard_browser PRIVATE
  DASHBOARD_ARTIFACT_DIR="${PROJECT_BINARY_DIR}/test-artifacts")
add_dependencies(test_dashboard_browser tweezers-monitor tweezers-launch tweezers-trials
  tweezers-sim tweezers-tracker tweezers-servo)
set_tests_properties(test_dashboard_browser PROPERTIES RUN_SERIAL TRUE)
