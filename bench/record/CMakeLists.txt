add_executable(bench_record bench_record.cpp)
target_link_libraries(bench_record PRIVATE tweezers::mcap tweezers::common tweezers_warnings)
set_target_properties(bench_record PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
