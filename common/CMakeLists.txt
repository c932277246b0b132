tweezers_add_library(NAME common
  SOURCES child_process.cpp cli.cpp clock.cpp config.cpp idle_poll.cpp log.cpp yaml_keys.cpp
  PUBLIC_DEPS yaml-cpp Threads::Threads)
