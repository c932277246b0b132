tweezers_add_test(NAME test_sim_world
  SOURCES test_target.cpp test_outcome.cpp test_actuator.cpp
          test_scenario.cpp
          test_rng.cpp test_world.cpp test_world_study.cpp
  DEPS tweezers::sim_world
  LABELS unit)

tweezers_add_test(NAME test_sim_frame
  SOURCES test_sim_frame.cpp
  DEPS tweezers::sim_frame tweezers::sim_render
  LABELS unit)

# The sim node's parts (sim/node/): plain ones here, the drivers with DDS below.
tweezers_add_test(NAME test_sim_node_parts
  SOURCES test_sim_messages.cpp test_trial_sequencer.cpp test_sim_tick.cpp
          test_realtime_driver.cpp
  DEPS tweezers::sim_node
  LABELS unit)
tweezers_add_test(NAME test_sim_node DDS
  SOURCES test_sim_node.cpp
  DEPS tweezers::sim_node
  LABELS integration TIMEOUT 120)
