# libFuzzer target for the hw datagram decoder. libFuzzer needs clang, and the main build
# is g++, so the target is compiled by invoking clang++ directly on the codec sources
# (only when clang++ is found). ctest runs it for a bounded time on the committed seed
# corpus; new inputs it finds go to a scratch corpus in the build tree.
find_program(TWEEZERS_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT TWEEZERS_CLANGXX)
  message(STATUS "fuzz/hw: clang++ not found, fuzz_hw_decoder not built")
  return()
endif()
set(src ${PROJECT_SOURCE_DIR})
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_hw_decoder)
set(sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_decoder.cpp ${src}/hw/protocol/codec.cpp
            ${src}/hw/protocol/crc32c.cpp)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${TWEEZERS_CLANGXX} -std=c++20 -g -O1 -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -Wall -Wextra -Werror -I${src} ${sources} -o ${fuzzer}
  DEPENDS ${sources} ${src}/hw/protocol/codec.hpp ${src}/hw/protocol/crc32c.hpp
  COMMENT "clang++ libFuzzer: fuzz_hw_decoder"
  VERBATIM)
add_custom_target(fuzz_hw_decoder ALL DEPENDS ${fuzzer})
if(TWEEZERS_BUILD_TESTS)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME fuzz_hw_decoder
    COMMAND ${fuzzer} -max_total_time=20 -rss_limit_mb=1024 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  set_tests_properties(fuzz_hw_decoder PROPERTIES TIMEOUT 90 LABELS fuzz)
endif()
