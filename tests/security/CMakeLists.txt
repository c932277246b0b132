# DDS Security: the runtime hook on plain data, access control across real processes,
# and the whole pipeline secured (scripts/make_security.sh runs into the test's temp dir).
set(security_env "TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR};FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/tweezers.xml")

tweezers_add_test(NAME test_security_options SOURCES test_options.cpp
  DEPS tweezers::runtime LABELS unit)

add_executable(security_peer security_peer.cpp)
target_link_libraries(security_peer PRIVATE tweezers::runtime tweezers_warnings)
set_target_properties(security_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

tweezers_add_test(NAME test_security_access DDS SOURCES test_access.cpp
  DEPS tweezers::runtime LABELS integration TIMEOUT 240)
target_compile_definitions(test_security_access PRIVATE SECURITY_PEER="$<TARGET_FILE:security_peer>")
add_dependencies(test_security_access security_peer)

# Which secured topics keep data-sharing (the pools the process maps).
tweezers_add_test(NAME test_security_data_sharing DDS SOURCES test_data_sharing.cpp
  DEPS tweezers::runtime LABELS integration TIMEOUT 240)

# The secured pipeline: a whole pipeline like tests/pipeline's, so it runs alone.
add_executable(test_security_trials_bin test_secured_trials.cpp)
target_link_libraries(test_security_trials_bin PRIVATE nlohmann_json::nlohmann_json
                      GTest::gtest_main tweezers_warnings)
target_include_directories(test_security_trials_bin PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
set_target_properties(test_security_trials_bin PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)
tweezers_take_domain(domain)
add_test(NAME test_security_trials COMMAND test_security_trials_bin)
set_tests_properties(test_security_trials PROPERTIES TIMEOUT 600 LABELS integration RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  ENVIRONMENT "TWEEZERS_TEST_DOMAIN=${domain};TWEEZERS_BIN_DIR=${PROJECT_BINARY_DIR}/bin;${security_env}")
