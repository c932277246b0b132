# compose: several nodes in one process. Above services/ and sim/: it is the one place
# that links every composable node (registry.cpp); the nodes know nothing of it.
tweezers_add_library(NAME compose
  SOURCES registry.cpp container.cpp
  PUBLIC_DEPS tweezers::common tweezers::runtime
  PRIVATE_DEPS tweezers::frame_grabber_component tweezers::sim_component tweezers::tracker_component tweezers::servo_component)

tweezers_add_executable(NAME tweezers-container SOURCES main.cpp DEPS tweezers::compose)
