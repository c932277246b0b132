# bench_monitor: the monitor's per-sample and per-report costs.
add_executable(bench_monitor bench_monitor.cpp)
target_link_libraries(bench_monitor PRIVATE tweezers::monitor benchmark::benchmark tweezers_warnings)
set_target_properties(bench_monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
