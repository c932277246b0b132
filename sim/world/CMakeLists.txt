tweezers_add_library(NAME sim_world
  SOURCES rng.cpp target.cpp outcome.cpp actuator.cpp scenario.cpp
          world_params.cpp world.cpp world_contact.cpp
  PUBLIC_DEPS tweezers::model tweezers::common Eigen3::Eigen)
