# bench_launch: the launcher's line splitting.
add_executable(bench_launch bench_launch.cpp)
target_link_libraries(bench_launch PRIVATE tweezers::launch benchmark::benchmark tweezers_warnings)
set_target_properties(bench_launch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
