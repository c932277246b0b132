add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE tweezers::model benchmark::benchmark tweezers_warnings)
set_target_properties(bench_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
