# hw/: the UDP protocol to the actuator controller, the bridge's command safety, the
# bridge node and the controller emulator (README.md).
tweezers_add_library(NAME hw_protocol
  SOURCES protocol/crc32c.cpp protocol/codec.cpp)
tweezers_add_library(NAME hw_safety
  SOURCES safety/limits.cpp safety/events.cpp safety/supervisor.cpp
  PUBLIC_DEPS tweezers::hw_protocol)
tweezers_add_library(NAME hw_link
  SOURCES link/udp_socket.cpp link/controller_link.cpp
  PUBLIC_DEPS tweezers::hw_safety)

# The emulator and the bridge read the joint table from model/.
if(TARGET tweezers::model)
  tweezers_add_library(NAME hw_emulator
    SOURCES emulator/plant.cpp emulator/server.cpp emulator/emulator_config.cpp
            emulator/error_report.cpp
    PUBLIC_DEPS tweezers::hw_link tweezers::model tweezers::common)
  tweezers_add_executable(NAME tweezers-hw-emulator SOURCES emulator/main.cpp
    DEPS tweezers::hw_emulator)
  tweezers_add_library(NAME hw_bridge_config SOURCES bridge/bridge_config.cpp
    PUBLIC_DEPS tweezers::hw_safety PRIVATE_DEPS tweezers::model tweezers::common)
endif()
if(TARGET tweezers::model AND TARGET tweezers::runtime)
  tweezers_add_library(NAME hw_bridge SOURCES bridge/messages.cpp bridge/diagnostics.cpp
    PUBLIC_DEPS tweezers::hw_link tweezers::runtime tweezers::msgs)
  tweezers_add_executable(NAME tweezers-hw-bridge SOURCES bridge/main.cpp
    DEPS tweezers::hw_bridge tweezers::hw_bridge_config tweezers::common)
endif()
