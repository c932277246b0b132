# services/launch: the process supervisor (no DDS): launch file parsing, the supervisor
# loop, and the tweezers-launch tool.
tweezers_add_library(NAME launch
  SOURCES supervisor.cpp spawn.cpp shm_zombies.cpp summary.cpp
  PUBLIC_DEPS tweezers::common)

tweezers_add_executable(NAME tweezers-launch SOURCES main.cpp DEPS tweezers::launch)
