# Whole-pipeline tests: real processes under tweezers-launch, driven by tweezers-trials.
tweezers_add_test(NAME test_pipeline_trials SOURCES test_trials.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 600)
tweezers_add_test(NAME test_pipeline_tracker_pause SOURCES test_tracker_pause.cpp
  DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 180)
