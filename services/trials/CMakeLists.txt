tweezers_add_library(NAME trials SOURCES outcome_stats.cpp cycle_stats.cpp plot.cpp report.cpp pipeline_process.cpp
  floor_priority.cpp seed_list.cpp
  PUBLIC_DEPS tweezers::common tweezers::launch PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
tweezers_add_executable(NAME tweezers-trials SOURCES main.cpp DEPS tweezers::trials tweezers::runtime)
