tweezers_add_test(NAME test_servo_parts
  SOURCES test_pseudo_inverse.cpp test_saturation.cpp test_gain.cpp test_strategy.cpp
          test_grasp.cpp test_freshness.cpp
  DEPS tweezers::servo LABELS unit)
