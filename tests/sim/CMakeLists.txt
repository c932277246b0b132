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
