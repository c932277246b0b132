# Whole-pipeline tests: real processes under tweezers-launch, driven by tweezers-trials.
tweezers_add_test(NAME test_pipeline_trials SOURCES test_trials.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 600)
tweezers_add_test(NAME test_pipeline_tracker_pause SOURCES test_tracker_pause.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
# Each runs a whole pipeline (four processes plus the driver); on a 2-core machine two at
# once, or beside the rest of the suite, would measure the machine rather than the code.
foreach(t test_pipeline_trials test_pipeline_tracker_pause)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()
