# libFuzzer targets for every parser of outside input (see README.md). They need clang++;
# without it they are skipped with a message. fuzz/hw is added by tests/hw.
# They compile the libraries they reach a second time (with clang++): a tree that only
# needs the service binaries can skip them with -DTWEEZERS_FUZZ=OFF.
option(TWEEZERS_FUZZ "Build the libFuzzer targets and run them in the suite" ON)
if(NOT TWEEZERS_FUZZ)
  return()
endif()
include(TweezersFuzz)
if(NOT TWEEZERS_CLANGXX)
  message(STATUS "fuzz: clang++ not found, the libFuzzer targets are not built")
  return()
endif()
file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(child IN LISTS children)
  if(NOT child STREQUAL "hw" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
