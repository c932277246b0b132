# Whole-pipeline tests: real processes under tweezers-launch, driven by tweezers-trials.
tweezers_add_test(NAME test_pipeline_trials SOURCES test_trials.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 600)
