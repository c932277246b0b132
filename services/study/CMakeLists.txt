find_package(nlohmann_json 3 REQUIRED)
tweezers_add_library(NAME study SOURCES study_file.cpp config_tree.cpp paired_stats.cpp seeds.cpp
  trace_metrics.cpp study_report.cpp study_table.cpp cell_runner.cpp
  PUBLIC_DEPS tweezers::common yaml-cpp nlohmann_json::nlohmann_json)
tweezers_add_executable(NAME tweezers-study SOURCES main.cpp DEPS tweezers::study)
# The plots (matplotlib), installed beside the binary that calls them.
configure_file(plot_study.py ${CMAKE_BINARY_DIR}/bin/tweezers-study-plot COPYONLY)
