tweezers_add_test(NAME test_servo_parts
  SOURCES test_pseudo_inverse.cpp test_saturation.cpp test_gain.cpp test_strategy.cpp
          test_grasp.cpp test_freshness.cpp
  DEPS tweezers::servo LABELS unit)

tweezers_add_test(NAME test_servo_loop
  SOURCES test_config.cpp test_closed_loop.cpp test_grip_accel.cpp
  DEPS tweezers::servo LABELS unit)
target_compile_definitions(test_servo_loop PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

tweezers_add_test(NAME test_servo_no_alloc
  SOURCES test_no_alloc.cpp
  DEPS tweezers::servo LABELS unit)
target_compile_definitions(test_servo_no_alloc PRIVATE
  TWEEZERS_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")

# The node as a process on its own DDS domain (needs tweezers-servo built).
tweezers_add_test(NAME test_servo_node DDS
  SOURCES test_servo_node.cpp
  DEPS tweezers::runtime tweezers::model LABELS integration TIMEOUT 60)
add_dependencies(test_servo_node tweezers-servo)
