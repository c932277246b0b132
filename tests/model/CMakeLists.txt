# model/ tests: URDF refusals, the project's hand, Jacobians vs finite differences, camera
# and image Jacobian, Table I, Eq. 5 vs its integral, grip analysis, no allocation per cycle.
tweezers_add_test(NAME test_model
  SOURCES test_urdf_refusals.cpp test_hand_model.cpp test_kinematics.cpp test_camera.cpp
          test_contact.cpp test_finger_skin.cpp test_grip.cpp
  DEPS tweezers::model
  LABELS unit)
# Its own binary: it counts every allocation (tests/support/alloc_counter.hpp).
tweezers_add_test(NAME test_model_no_allocation
  SOURCES test_no_allocation.cpp
  DEPS tweezers::model tweezers::test_alloc_counter
  LABELS unit)
# The tools, run as processes from TWEEZERS_BIN_DIR.
tweezers_add_test(NAME test_model_tools
  SOURCES test_tools.cpp
  LABELS integration)
add_dependencies(test_model_tools tweezers-model tweezers-finger)
