# Deployment across hosts: the sim pipeline on three network-namespace hosts joined by
# veths, discovery by multicast and by a Fast DDS Discovery Server. Runs as root (skips
# otherwise). No domain id is taken: the participants live in the test's own namespaces,
# where no other test's traffic can reach them. RUN_SERIAL: whole pipelines.
# ci_required: CI runs as root on a machine that can make the cell, so a skip there means
# the test stopped running, and CI fails (scripts/test.sh).
tweezers_add_test(NAME test_deploy_cross_host SOURCES test_cross_host.cpp
  DEPS tweezers::common nlohmann_json::nlohmann_json LABELS integration ci_required TIMEOUT 150)
if(TARGET test_deploy_cross_host)
  set_tests_properties(test_deploy_cross_host PROPERTIES RUN_SERIAL TRUE)
  add_dependencies(test_deploy_cross_host tweezers-launch tweezers-sim tweezers-tracker
                   tweezers-servo tweezers-monitor tweezers-trials)
endif()

# Real time across hosts whose CLOCK_MONOTONIC differ: $TWEEZERS_CLOCK=tai keeps the
# servo's features fresh (the default does not). Root, RUN_SERIAL, as above.
tweezers_add_test(NAME test_deploy_cross_host_clock SOURCES test_cross_host_clock.cpp
  DEPS tweezers::common nlohmann_json::nlohmann_json LABELS integration ci_required TIMEOUT 150)
if(TARGET test_deploy_cross_host_clock)
  set_tests_properties(test_deploy_cross_host_clock PROPERTIES RUN_SERIAL TRUE)
  add_dependencies(test_deploy_cross_host_clock tweezers-launch tweezers-sim tweezers-tracker
                   tweezers-servo tweezers-monitor tweezers-trials)
endif()

tweezers_add_test(NAME test_deploy_mlock DDS SOURCES test_mlock.cpp
  DEPS tweezers::runtime LABELS unit)

# The systemd unit templates (config/systemd/), checked by systemd-analyze verify.
add_test(NAME test_deploy_systemd_units COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_units.sh)
set_tests_properties(test_deploy_systemd_units PROPERTIES LABELS unit TIMEOUT 60
  SKIP_RETURN_CODE 77 ENVIRONMENT "TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
