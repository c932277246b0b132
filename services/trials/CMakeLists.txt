tweezers_add_library(NAME trials SOURCES outcome_stats.cpp cycle_stats.cpp plot.cpp report.cpp pipeline_process.cpp
  floor_priority.cpp restarts.cpp progress.cpp run_configs.cpp figures.cpp seed_list.cpp
  PUBLIC_DEPS tweezers::common PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
# The figures' script, found in the source tree by a build from it, else installed beside bin/.
target_compile_definitions(tweezers_trials PRIVATE
  TWEEZERS_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_trials.py")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_trials.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tweezers)
tweezers_add_executable(NAME tweezers-trials SOURCES main.cpp DEPS tweezers::trials tweezers::runtime)
