tweezers_add_test(NAME test_launch_spec SOURCES test_launch_spec.cpp test_shm_zombies.cpp
  DEPS tweezers::launch LABELS unit)
tweezers_add_test(NAME test_launch_compose SOURCES test_launch_compose.cpp
  DEPS tweezers::common LABELS unit)

# Runs the real tweezers-launch binary on /bin/sh scripts.
tweezers_add_test(NAME test_launch_processes SOURCES test_launch_processes.cpp
  DEPS tweezers::launch LABELS integration TIMEOUT 120)
add_dependencies(test_launch_processes tweezers-launch)
# The same on dying parents and launchers, signals and scheduling.
tweezers_add_test(NAME test_launch_os SOURCES test_launch_os.cpp
  DEPS tweezers::launch LABELS integration TIMEOUT 120)
add_dependencies(test_launch_os tweezers-launch)
