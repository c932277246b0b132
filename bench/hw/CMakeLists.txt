if(TARGET tweezers-hw-emulator)
  add_executable(bench_hw bench_hw.cpp)
  target_link_libraries(bench_hw PRIVATE tweezers::hw_link tweezers::hw_bridge_config
                        tweezers::common benchmark::benchmark tweezers_warnings)
  target_compile_definitions(bench_hw PRIVATE
    TWEEZERS_HW_EMULATOR="$<TARGET_FILE:tweezers-hw-emulator>"
    TWEEZERS_HW_EMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/config/services/hw_emulator.yaml"
    TWEEZERS_HW_BRIDGE_CONFIG="${PROJECT_SOURCE_DIR}/config/services/hw_bridge.yaml")
  add_dependencies(bench_hw tweezers-hw-emulator)
  set_target_properties(bench_hw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
