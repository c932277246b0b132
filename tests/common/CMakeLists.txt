tweezers_add_test(NAME test_common SOURCES test_config.cpp test_cli.cpp test_json.cpp test_clock.cpp
  test_idle_poll.cpp test_provenance.cpp test_run_main.cpp test_stats.cpp
  DEPS tweezers::common nlohmann_json::nlohmann_json LABELS unit)
# Every executable's command line, run as processes from TWEEZERS_BIN_DIR.
tweezers_add_test(NAME test_cli_tools SOURCES test_cli_tools.cpp LABELS integration)
add_dependencies(test_cli_tools tweezers-trials tweezers-servo tweezers-monitor tweezers-hw-bridge
  tweezers-hw-emulator tweezers-roundtrip tweezers-sim tweezers-tracker tweezers-finger
  tweezers-frame-grabber tweezers-launch tweezers-model)
# scripts/test.sh's closing line and its CI rule for skipped ci_required tests.
add_test(NAME test_scripts_test_summary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_summary_script.sh
  ${PROJECT_SOURCE_DIR}/scripts/test_summary.sh)
set_tests_properties(test_scripts_test_summary PROPERTIES LABELS unit TIMEOUT 60)
