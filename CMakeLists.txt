cmake_minimum_required(VERSION 3.22)
project(tweezers VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, where installed, makes a rebuild in a fresh clone (CI, a second worktree) cheap;
# scripts/setup.sh sets CCACHE_BASEDIR to the source root so clones share entries.
find_program(TWEEZERS_CCACHE ccache)
if(TWEEZERS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${TWEEZERS_CCACHE})
endif()

option(TWEEZERS_WERROR "Treat warnings as errors" OFF)
option(TWEEZERS_BUILD_TESTS "Build the tests" ON)
option(TWEEZERS_BUILD_BENCH "Build the benchmarks" ON)
option(TWEEZERS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings apply to our own sources only (generated DDS code is compiled without them).
add_library(tweezers_warnings INTERFACE)
target_compile_options(tweezers_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
                       -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
                       # C++20 designated initializers leave defaulted members out on purpose.
                       -Wno-missing-field-initializers
                       $<$<BOOL:${TWEEZERS_WERROR}>:-Werror>)
if(TWEEZERS_SANITIZE)
  # -fno-sanitize=alignment: Fast DDS 2.9.1 hands out zero-copy samples (writer loans,
  # data-sharing takes) 4 bytes past an 8-byte boundary (the payload's 4-byte encapsulation
  # header), so every node that touches a loaned Frame trips the check on uint64 stamps.
  # x86-64 and AArch64 load misaligned scalars; the check stays on in the fuzz targets,
  # which are where our own parsing of outside bytes is exercised.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 with ASan reports libstdc++'s own std::regex/std::function internals as maybe
  # uninitialized (GCC bug 105562); it stays a warning there, an error in the normal build.
  target_compile_options(tweezers_warnings INTERFACE -Wno-error=maybe-uninitialized)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TweezersComponent)
include(TweezersSubdirs)

find_package(Threads REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(urdfdom REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)  # common/cli.cpp
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # common/provenance.cpp: config SHA-256
find_package(tinyxml2 REQUIRED)  # runtime/security_check.cpp: the signed documents
find_package(nlohmann_json 3 REQUIRED)  # common/json.hpp; the tests read the tools' --json output
find_program(FASTDDSGEN fastddsgen REQUIRED)

if(TWEEZERS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(TWEEZERS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(runtime)
add_subdirectory(services)
add_subdirectory(hw)
add_subdirectory(sim)
# Above services, hw and sim: the composed process links the nodes it can run.
add_subdirectory(compose)
if(TWEEZERS_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(TWEEZERS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(EXPORT tweezersTargets NAMESPACE tweezers:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tweezers)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tweezers/config)
