# World state -> frames and the sim's configuration (DDS-free, shared by the tool, the
# tests and the benchmarks).
tweezers_add_library(NAME sim_frame
  SOURCES frame_scene.cpp sim_config.cpp
  PUBLIC_DEPS tweezers::sim_world tweezers::sim_render_camera)

# The sim node's parts (sim_node.hpp binds them to the lifecycle host), and the node with
# its command line as a component (component.hpp): tweezers-sim runs it alone,
# tweezers-container beside others in one process.
tweezers_add_library(NAME sim_node
  SOURCES messages.cpp trial_sequencer.cpp tick.cpp tick_publisher.cpp sim_cell.cpp
          lockstep_driver.cpp realtime_driver.cpp sim_node.cpp
  PUBLIC_DEPS tweezers::sim_frame tweezers::sim_render tweezers::runtime)

tweezers_add_library(NAME sim_component
  SOURCES component.cpp
  PUBLIC_DEPS tweezers::sim_node)

tweezers_add_executable(NAME tweezers-sim SOURCES render_main.cpp DEPS tweezers::sim_component)
