tweezers_add_library(NAME common
  SOURCES cli.cpp config.cpp log.cpp
  PUBLIC_DEPS yaml-cpp Threads::Threads)
