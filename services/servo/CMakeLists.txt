# servo: the IBVS law and grasp strategies (tweezers::servo, no DDS) and its node.
tweezers_add_library(NAME servo
  SOURCES names.cpp pseudo_inverse.cpp null_space.cpp saturation.cpp gain.cpp strategy.cpp
          freshness.cpp grasp.cpp config.cpp grip_forces.cpp grip_accel.cpp intercept.cpp
          controller.cpp controller_setup.cpp incarnation.cpp jaw_aim.cpp
          joint_tables.cpp
  PUBLIC_DEPS tweezers::model tweezers::common Eigen3::Eigen)

# Message conversions: the only servo code that sees DDS types (no participant).
tweezers_add_library(NAME servo_messages
  SOURCES messages.cpp
  PUBLIC_DEPS tweezers::servo tweezers::msgs)

# The node and its command line as a component (component.hpp): tweezers-servo runs it
# alone, tweezers-container beside others in one process.
tweezers_add_library(NAME servo_component
  SOURCES component.cpp node.cpp
  PUBLIC_DEPS tweezers::servo_messages tweezers::runtime)

tweezers_add_executable(NAME tweezers-servo SOURCES servo_main.cpp DEPS tweezers::servo_component)
