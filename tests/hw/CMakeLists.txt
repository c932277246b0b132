tweezers_add_test(NAME test_hw_codec SOURCES test_codec.cpp DEPS tweezers::hw_protocol LABELS unit)
tweezers_add_test(NAME test_hw_safety SOURCES test_supervisor.cpp DEPS tweezers::hw_safety LABELS unit)
tweezers_add_test(NAME test_hw_safety_order SOURCES test_supervisor_order.cpp
  DEPS tweezers::hw_safety LABELS unit)
if(TARGET tweezers-hw-emulator)
  tweezers_add_test(NAME test_hw_loopback SOURCES test_loopback.cpp
    DEPS tweezers::hw_link tweezers::hw_bridge_config tweezers::common LABELS integration
    TIMEOUT 120)
  add_dependencies(test_hw_loopback tweezers-hw-emulator)
endif()
# The fuzz target lives in fuzz/hw (the root CMakeLists.txt does not add fuzz/).
add_subdirectory(${PROJECT_SOURCE_DIR}/fuzz/hw ${PROJECT_BINARY_DIR}/fuzz/hw)
if(TARGET tweezers-hw-bridge)
  tweezers_add_test(NAME test_hw_bridge_node DDS SOURCES test_bridge_node.cpp
    DEPS tweezers::runtime tweezers::model tweezers::common LABELS integration TIMEOUT 120)
  add_dependencies(test_hw_bridge_node tweezers-hw-bridge tweezers-hw-emulator)
endif()
if(TARGET tweezers::hw_emulator)
  tweezers_add_test(NAME test_hw_no_alloc SOURCES test_no_alloc.cpp
    DEPS tweezers::hw_emulator tweezers::hw_bridge_config tweezers::test_alloc_counter LABELS unit)
endif()
if(TARGET tweezers::hw_emulator)
  tweezers_add_test(NAME test_hw_emulator_errors SOURCES test_error_report.cpp
    DEPS tweezers::hw_emulator LABELS unit)
  tweezers_add_test(NAME test_hw_config SOURCES test_config.cpp
    DEPS tweezers::hw_emulator tweezers::hw_bridge_config LABELS unit)
endif()
if(TARGET tweezers::hw_bridge)
  tweezers_add_test(NAME test_hw_messages SOURCES test_messages.cpp DEPS tweezers::hw_bridge
    LABELS unit)
endif()
if(TARGET tweezers-hw-bridge)
  # Faults survived (docs/design/fault-injection.md): the controller going silent under the
  # real bridge process.
  tweezers_add_test(NAME test_hw_bridge_controller_silent DDS
    SOURCES test_bridge_controller_silent.cpp
    DEPS tweezers::runtime tweezers::model tweezers::common LABELS integration TIMEOUT 120)
  add_dependencies(test_hw_bridge_controller_silent tweezers-hw-bridge tweezers-hw-emulator)
endif()
if(TARGET tweezers-hw-bridge AND TARGET tweezers-servo AND TARGET tweezers-launch)
  # A servo killed and restarted under tweezers-launch with the bridge and the emulator:
  # the motor moves again; the bridge's safety figures.
  tweezers_add_test(NAME test_hw_servo_restart DDS SOURCES test_servo_restart.cpp
    DEPS tweezers::runtime nlohmann_json::nlohmann_json LABELS integration TIMEOUT 120)
  add_dependencies(test_hw_servo_restart tweezers-hw-bridge tweezers-hw-emulator tweezers-servo
    tweezers-launch)
  set_tests_properties(test_hw_servo_restart PROPERTIES RUN_SERIAL TRUE)
endif()
