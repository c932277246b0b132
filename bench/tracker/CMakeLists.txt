# The independent frames of tests/tracker, compiled in (the tests may be off here).
add_executable(bench_tracker bench_tracker.cpp bench_independent.cpp
  ${PROJECT_SOURCE_DIR}/tests/tracker/independent_frames.cpp)
target_link_libraries(bench_tracker PRIVATE tweezers::tracker tweezers::sim_render
                      benchmark::benchmark tweezers_warnings)
set_target_properties(bench_tracker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# ViSP's vpDot2 is the comparison, not a dependency: without it the benchmark runs the
# tracker alone. Debian ships ViSP's libraries without VISPConfig.cmake unless libvisp-dev
# is installed, so the blob library is also looked for directly. ViSP 3.5's headers are
# not C++20, so the wrapper is built as C++17.
find_package(VISP QUIET COMPONENTS visp_blob)
if(VISP_FOUND)
  set(tweezers_visp_libs ${VISP_LIBRARIES})
  set(tweezers_visp_include ${VISP_INCLUDE_DIRS})
else()
  find_path(TWEEZERS_VISP_INCLUDE visp3/blob/vpDot2.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE})
  find_library(TWEEZERS_VISP_BLOB visp_blob)
  find_library(TWEEZERS_VISP_CORE visp_core)
  if(TWEEZERS_VISP_INCLUDE AND TWEEZERS_VISP_BLOB AND TWEEZERS_VISP_CORE)
    set(tweezers_visp_libs ${TWEEZERS_VISP_BLOB} ${TWEEZERS_VISP_CORE})
    set(tweezers_visp_include ${TWEEZERS_VISP_INCLUDE})
  endif()
endif()
if(tweezers_visp_libs)
  add_library(bench_tracker_visp STATIC visp_dot2.cpp)
  set_target_properties(bench_tracker_visp PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_include_directories(bench_tracker_visp PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(bench_tracker_visp SYSTEM PRIVATE ${tweezers_visp_include})
  target_link_libraries(bench_tracker_visp PRIVATE ${tweezers_visp_libs})
  target_link_libraries(bench_tracker PRIVATE bench_tracker_visp)
  target_compile_definitions(bench_tracker PRIVATE TWEEZERS_HAVE_VISP)
else()
  message(STATUS "bench_tracker: ViSP (vpDot2) not found, comparison skipped")
endif()
