# Whole-pipeline tests: real processes under tweezers-launch, driven by tweezers-trials.
add_executable(test_pipeline_trials_bin test_trials.cpp)
target_link_libraries(test_pipeline_trials_bin PRIVATE nlohmann_json::nlohmann_json
                      GTest::gtest_main tweezers_warnings)
target_include_directories(test_pipeline_trials_bin PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
set_target_properties(test_pipeline_trials_bin PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)

# One ctest entry per scenario (>= 8 grasps of 10 in lockstep), and one for determinism.
set(pipeline_env "TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TWEEZERS_BIN_DIR=${PROJECT_BINARY_DIR}/bin;FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/tweezers.xml")
foreach(scenario plane_slide upward downward)
  tweezers_take_domain(domain)
  add_test(NAME test_pipeline_trials_${scenario}
           COMMAND test_pipeline_trials_bin --gtest_filter=Pipeline.TenLockstepTrials*)
  set_tests_properties(test_pipeline_trials_${scenario} PROPERTIES TIMEOUT 400 LABELS integration
    RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ENVIRONMENT "TWEEZERS_TEST_DOMAIN=${domain};TWEEZERS_TRIAL_SCENARIO=${scenario};${pipeline_env}")
endforeach()
tweezers_take_domain(domain)
add_test(NAME test_pipeline_determinism
         COMMAND test_pipeline_trials_bin --gtest_filter=Pipeline.SameSeed*)
set_tests_properties(test_pipeline_determinism PROPERTIES TIMEOUT 400 LABELS integration
  RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ENVIRONMENT "TWEEZERS_TEST_DOMAIN=${domain};${pipeline_env}")

# Lockstep outcomes and times for seed 7 against tests/pipeline/data/lockstep_seed7.json.
tweezers_take_domain(domain)
add_test(NAME test_pipeline_golden
         COMMAND test_pipeline_trials_bin --gtest_filter=Pipeline.LockstepSeedSeven*)
set_tests_properties(test_pipeline_golden PROPERTIES TIMEOUT 400 LABELS integration
  RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ENVIRONMENT "TWEEZERS_TEST_DOMAIN=${domain};${pipeline_env}")

tweezers_add_test(NAME test_pipeline_tracker_pause DDS SOURCES test_tracker_pause.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
# Each runs a whole pipeline (four processes plus the driver); on a 2-core machine two at
# once, or beside the rest of the suite, would measure the machine rather than the code.
set_tests_properties(test_pipeline_tracker_pause PROPERTIES RUN_SERIAL TRUE)

# Faults survived (docs/design/fault-injection.md): the tracker killed mid-trial, 10% of
# data messages dropped.
tweezers_add_test(NAME test_pipeline_tracker_kill DDS SOURCES test_tracker_kill.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
tweezers_add_test(NAME test_pipeline_fault_drop DDS SOURCES test_fault_drop.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 240)
set_tests_properties(test_pipeline_tracker_kill test_pipeline_fault_drop PROPERTIES RUN_SERIAL TRUE)

# A SIGKILLed trial runner: its pipeline stops by SIGTERM and leaves nothing in /dev/shm.
tweezers_add_test(NAME test_pipeline_runner_sigkill DDS SOURCES test_runner_sigkill.cpp
  DEPS tweezers::common LABELS integration TIMEOUT 180)
add_dependencies(test_pipeline_runner_sigkill tweezers-trials tweezers-launch tweezers-sim
  tweezers-tracker tweezers-servo tweezers-monitor)
set_tests_properties(test_pipeline_runner_sigkill PROPERTIES RUN_SERIAL TRUE)

# A process killed mid-run: its restart count and times in report.json, trials marked.
tweezers_add_test(NAME test_pipeline_report_restarts DDS SOURCES test_report_restarts.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 300)
add_dependencies(test_pipeline_report_restarts tweezers-trials tweezers-launch tweezers-sim
  tweezers-tracker tweezers-servo tweezers-monitor)
set_tests_properties(test_pipeline_report_restarts PROPERTIES RUN_SERIAL TRUE)
# The main job in a terminal (a pseudo-terminal), where the progress bar is drawn.
tweezers_add_test(NAME test_pipeline_trials_pty DDS SOURCES test_trials_pty.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
set_tests_properties(test_pipeline_trials_pty PROPERTIES RUN_SERIAL TRUE)
# --video / --filmstrip on one trial: the MP4 opens again, the PNG has whole panels.
tweezers_add_test(NAME test_pipeline_trials_video DDS SOURCES test_trials_video.cpp
  DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_videoio
  LABELS integration TIMEOUT 180)
add_dependencies(test_pipeline_trials_video tweezers-trials tweezers-launch tweezers-sim
  tweezers-tracker tweezers-servo tweezers-monitor)
set_tests_properties(test_pipeline_trials_video PROPERTIES RUN_SERIAL TRUE)

# config/launch/sim-composed.yaml: sim, tracker and servo in one process, lockstep outcomes
# against the golden file, real-time trials, the monitor apart seeing every topic.
tweezers_add_test(NAME test_pipeline_composed DDS SOURCES test_composed.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 300)
add_dependencies(test_pipeline_composed tweezers-trials tweezers-launch tweezers-container
  tweezers-monitor)
set_tests_properties(test_pipeline_composed PROPERTIES RUN_SERIAL TRUE)
