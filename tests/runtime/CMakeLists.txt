tweezers_add_test(NAME test_runtime_unit SOURCES test_loop.cpp test_shutdown.cpp test_msgs_types.cpp
  test_shm_first_udp.cpp test_teardown_deadline.cpp
  test_housekeeping.cpp test_observer.cpp
  DEPS tweezers::runtime LABELS unit)

# A second process for the two-process tests.
add_executable(runtime_peer runtime_peer.cpp)
target_link_libraries(runtime_peer PRIVATE tweezers::runtime tweezers_warnings)
set_target_properties(runtime_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

tweezers_add_test(NAME test_runtime_two_process DDS SOURCES test_two_process.cpp test_polled_reader.cpp
  DEPS tweezers::runtime LABELS integration TIMEOUT 120)
target_compile_definitions(test_runtime_two_process PRIVATE
  RUNTIME_PEER="$<TARGET_FILE:runtime_peer>")
add_dependencies(test_runtime_two_process runtime_peer)

tweezers_add_test(NAME test_runtime_node_qos DDS SOURCES test_dds_threads.cpp test_entity_overrides.cpp
  test_sample_timers.cpp test_frame_data_sharing.cpp
  test_shared_memory_off.cpp
  test_writer_liveliness.cpp
  DEPS tweezers::runtime LABELS integration)

# The lockstep protocol with plain numbers; the lifecycle host with a real Node.
tweezers_add_test(NAME test_runtime_lockstep_clock SOURCES test_lockstep_clock.cpp
  DEPS tweezers::runtime LABELS unit)
tweezers_add_test(NAME test_runtime_lifecycle DDS SOURCES test_lifecycle.cpp
  DEPS tweezers::runtime LABELS integration TIMEOUT 120)
# MANUAL_BY_TOPIC profiles in a process of their own (Fast DDS loads profiles once).
tweezers_add_test(NAME test_runtime_liveliness_by_topic DDS SOURCES test_liveliness_by_topic.cpp
  DEPS tweezers::runtime LABELS integration)
