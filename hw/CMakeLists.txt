# hw/: the UDP protocol to the actuator controller, the bridge's command safety, the
# bridge node and the controller emulator (README.md).
tweezers_add_library(NAME hw_protocol
  SOURCES protocol/crc32c.cpp protocol/codec.cpp)
tweezers_add_library(NAME hw_safety
  SOURCES safety/limits.cpp safety/events.cpp safety/supervisor.cpp
  PUBLIC_DEPS tweezers::hw_protocol)
