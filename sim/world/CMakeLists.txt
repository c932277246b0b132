tweezers_add_library(NAME sim_world
  SOURCES rng.cpp target.cpp outcome.cpp lockstep.cpp actuator.cpp scenario.cpp
  PUBLIC_DEPS tweezers::common Eigen3::Eigen)
