add_executable(bench_sim_render bench_render.cpp)
target_link_libraries(bench_sim_render PRIVATE tweezers::sim_render tweezers::common benchmark::benchmark
                      tweezers_warnings)
set_target_properties(bench_sim_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bench)
