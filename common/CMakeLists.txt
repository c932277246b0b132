# The build's identity (build_info.hpp) is regenerated at every build, so --version and
# the reports' provenance name the commit built.
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_info_values.cpp)
set(build_info_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info_cpp}
  -DVERSION=${PROJECT_VERSION} -DFASTDDS_VERSION=${fastrtps_VERSION}
  "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE})
execute_process(COMMAND ${CMAKE_COMMAND} ${build_info_args} -P ${PROJECT_SOURCE_DIR}/cmake/TweezersBuildInfo.cmake)
add_custom_target(tweezers_build_info
  COMMAND ${CMAKE_COMMAND} ${build_info_args} -P ${PROJECT_SOURCE_DIR}/cmake/TweezersBuildInfo.cmake
  BYPRODUCTS ${build_info_cpp})

tweezers_add_library(NAME common
  SOURCES build_info.cpp ${build_info_cpp} child_process.cpp cli.cpp clock.cpp config.cpp json.cpp
    idle_poll.cpp component_argv.cpp launch_compose.cpp launch_spec.cpp log.cpp provenance.cpp run_main.cpp yaml_keys.cpp
  PUBLIC_DEPS yaml-cpp Threads::Threads PRIVATE_DEPS CLI11::CLI11 nlohmann_json::nlohmann_json OpenSSL::Crypto)
add_dependencies(tweezers_common tweezers_build_info)
