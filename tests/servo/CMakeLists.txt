tweezers_add_test(NAME test_servo_parts
  SOURCES test_pseudo_inverse.cpp test_saturation.cpp test_gain.cpp test_strategy.cpp
          test_grasp.cpp test_freshness.cpp test_intercept.cpp
  DEPS tweezers::servo LABELS unit)

tweezers_add_test(NAME test_servo_loop
  SOURCES test_config.cpp test_closed_loop.cpp test_grip_accel.cpp test_jaw_aim.cpp
          test_joint_tables.cpp
  DEPS tweezers::servo LABELS unit)
target_compile_definitions(test_servo_loop PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

tweezers_add_test(NAME test_servo_no_alloc
  SOURCES test_no_alloc.cpp
  DEPS tweezers::servo tweezers::test_alloc_counter LABELS unit)
target_compile_definitions(test_servo_no_alloc PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

# The node as a process on its own DDS domain (needs tweezers-servo built).
tweezers_add_test(NAME test_servo_node DDS
  SOURCES test_servo_node.cpp
  DEPS tweezers::runtime tweezers::model LABELS integration TIMEOUT 60)
add_dependencies(test_servo_node tweezers-servo)

# The servo against sim/world in one process (no DDS, no tracker): a test, and a
# development tool for tuning the strategies (servo_sim_lab SCENARIO|FILE N [SEED0]
# [NOISE_PX]; LAB_TRACE=1 prints every frame, LAB_SERVO_YAML=FILE another servo config).
tweezers_add_test(NAME test_servo_sim_loop
  SOURCES test_sim_loop.cpp sim_loop.cpp
  DEPS tweezers::servo tweezers::sim_world LABELS unit)
target_compile_definitions(test_servo_sim_loop PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
add_executable(servo_sim_lab sim_lab.cpp sim_loop.cpp)
target_link_libraries(servo_sim_lab PRIVATE tweezers::servo tweezers::sim_world tweezers_warnings)
target_compile_definitions(servo_sim_lab PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
