find_package(ZLIB REQUIRED)
tweezers_add_test(NAME test_mcap SOURCES test_mcap.cpp test_mcap_malformed.cpp test_mcap_borrowed.cpp
  DEPS tweezers::mcap LABELS unit)
# Both ways of writing the file, through the page cache and O_DIRECT.
tweezers_add_test(NAME test_record_file_out SOURCES test_file_out.cpp
  DEPS tweezers::mcap LABELS unit)

# Files from the reference writer (@mcap/core under node: js/write.js; skipped, saying so,
# without node_modules) read by the reader, tweezers-topic and tweezers-replay.
tweezers_add_test(NAME test_mcap_interop DDS SOURCES test_mcap_interop.cpp
  DEPS tweezers::mcap tweezers::record_catalog tweezers::topic tweezers::common
       nlohmann_json::nlohmann_json ZLIB::ZLIB
  LABELS integration TIMEOUT 240)
add_dependencies(test_mcap_interop tweezers-topic tweezers-replay)

# Publishes known samples for the recorder's tests (not installed).
add_executable(record_publisher record_publisher.cpp)
target_link_libraries(record_publisher PRIVATE tweezers::runtime nlohmann_json::nlohmann_json
                      ZLIB::ZLIB tweezers_warnings)
set_target_properties(record_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# The recorder on a live domain, checked by this project's reader and by the reference
# reader (@mcap/core under node: js/check.js; skipped, saying so, without node_modules).
tweezers_add_test(NAME test_record DDS SOURCES test_record.cpp
  DEPS tweezers::mcap tweezers::common nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
add_dependencies(test_record record_publisher tweezers-record)
set_property(TEST test_record APPEND PROPERTY ENVIRONMENT
  "TWEEZERS_TEST_BIN_DIR=${PROJECT_BINARY_DIR}/tests")

# Lockstep replay into a fresh tracker and servo gives back the recorded answers.
tweezers_add_test(NAME test_replay_lockstep DDS SOURCES test_replay_lockstep.cpp
  DEPS tweezers::mcap tweezers::record_catalog tweezers::common nlohmann_json::nlohmann_json
  LABELS integration TIMEOUT 400)
add_dependencies(test_replay_lockstep tweezers-record tweezers-replay tweezers-trials
                 tweezers-tracker tweezers-servo tweezers-sim tweezers-launch tweezers-monitor)
# It runs a whole pipeline: alone, as the other pipeline tests.
set_tests_properties(test_replay_lockstep PROPERTIES RUN_SERIAL TRUE)

tweezers_add_test(NAME test_lockstep_queue SOURCES test_lockstep_queue.cpp
  DEPS tweezers::replay_order LABELS unit)

tweezers_add_test(NAME test_record_queue SOURCES test_record_queue.cpp
  DEPS tweezers::mcap LABELS unit)
