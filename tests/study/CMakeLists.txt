tweezers_add_test(NAME test_study SOURCES test_paired_stats.cpp test_study_file.cpp
  test_config_tree.cpp test_trace_metrics.cpp test_study_report.cpp
  DEPS tweezers::study tweezers::trials tweezers::servo tweezers::sim_frame LABELS unit)
# The real pipeline under tweezers-study (a whole run, two shards and their merge).
tweezers_add_test(NAME test_study_pipeline DDS SOURCES test_study_pipeline.cpp
  DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 900)
set_tests_properties(test_study_pipeline PROPERTIES RUN_SERIAL TRUE)
# The Slurm job array (scripts/slurm/study.sbatch) on a one-node cluster the test starts;
# skipped (77) with the reason where munge or Slurm cannot start.
tweezers_take_domain(study_slurm_domain)
add_test(NAME test_study_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_study_slurm.sh)
set_tests_properties(test_study_slurm PROPERTIES TIMEOUT 900 LABELS integration RUN_SERIAL TRUE
  SKIP_RETURN_CODE 77 ENVIRONMENT
  "TWEEZERS_TEST_DOMAIN=${study_slurm_domain};TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TWEEZERS_BIN_DIR=${PROJECT_BINARY_DIR}/bin;FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/tweezers.xml")
