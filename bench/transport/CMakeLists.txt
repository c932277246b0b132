tweezers_add_executable(NAME tweezers-bench-frames SOURCES frame_transport_main.cpp
  DEPS tweezers::runtime)
