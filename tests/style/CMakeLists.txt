# The size rule of CONTRIBUTING.md over the whole tree: no function over 80 lines and no
# source over 400 (scripts/check_sizes.py), and the check shown able to fail: the same
# script with a 5-line limit must find offenders in a real source.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_style_sizes
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_sizes.py
          --root ${PROJECT_SOURCE_DIR})
add_test(NAME test_style_sizes_can_fail
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_sizes.py
          --root ${PROJECT_SOURCE_DIR} --max-function 5
          ${PROJECT_SOURCE_DIR}/runtime/lifecycle.cpp)
set_tests_properties(test_style_sizes test_style_sizes_can_fail PROPERTIES LABELS unit)
set_tests_properties(test_style_sizes_can_fail PROPERTIES WILL_FAIL TRUE)
