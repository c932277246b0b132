add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE tweezers::sim_frame tweezers::sim_render benchmark::benchmark
                      tweezers_warnings)
set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
