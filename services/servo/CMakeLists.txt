# servo: the IBVS law and grasp strategies (tweezers::servo, no DDS) and its node.
tweezers_add_library(NAME servo
  SOURCES names.cpp pseudo_inverse.cpp null_space.cpp saturation.cpp gain.cpp strategy.cpp
          freshness.cpp grasp.cpp config.cpp grip_forces.cpp controller.cpp
  PUBLIC_DEPS tweezers::model tweezers::common Eigen3::Eigen)
