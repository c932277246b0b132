tweezers_add_executable(NAME tweezers-bench-frames SOURCES frame_transport_main.cpp
  DEPS tweezers::runtime)
tweezers_add_executable(NAME tweezers-bench-timer-wakes SOURCES timer_wakes_main.cpp
  DEPS tweezers::runtime)
