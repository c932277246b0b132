# World state -> frames and the sim's configuration (DDS-free, shared by the tool, the
# tests and the benchmarks).
tweezers_add_library(NAME sim_frame
  SOURCES frame_scene.cpp sim_config.cpp
  PUBLIC_DEPS tweezers::sim_world tweezers::sim_render_camera)

tweezers_add_executable(NAME tweezers-sim
  SOURCES render_main.cpp sim_node.cpp
  DEPS tweezers::sim_frame tweezers::sim_render tweezers::runtime)
