# libFuzzer targets over the project's own libraries. libFuzzer needs clang's coverage
# instrumentation and the main build is g++, so each project library a fuzzer needs is
# compiled a second time by clang++ (-fsanitize=fuzzer-no-link,address,undefined) into
# build-*/fuzz/lib/lib<name>.a, with the include directories and definitions CMake
# computes for the g++ target (a generated response file), and the fuzzer is linked by
# clang++ against those archives and the system libraries named. ccache, when it is the
# compiler launcher, caches these compiles too.
include_guard(GLOBAL)

find_program(TWEEZERS_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
set(TWEEZERS_FUZZ_FLAGS -std=c++20 -g -O1 -fno-omit-frame-pointer
    -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(TWEEZERS_FUZZ_TIME 15 CACHE STRING "seconds ctest runs each libFuzzer target")

# The clang++ archive of project library <lib> (e.g. tweezers_model); made once.
function(tweezers_fuzz_library lib)
  if(TARGET fuzz_lib_${lib})
    return()
  endif()
  get_target_property(sources ${lib} SOURCES)
  get_target_property(source_dir ${lib} SOURCE_DIR)
  set(out_dir ${PROJECT_BINARY_DIR}/fuzz/lib)
  set(rsp ${out_dir}/${lib}.rsp)
  # /usr/include stays the compiler's own (as -I it would break libstdc++'s #include_next).
  set(incs "$<FILTER:$<TARGET_PROPERTY:${lib},INCLUDE_DIRECTORIES>,EXCLUDE,^/usr/include/?$>")
  # Empty entries dropped: a dependency's definitions that are all conditional and off
  # (nlohmann_json's) evaluate to ";;;;", which would leave a bare -D in the file.
  set(defs "$<FILTER:$<TARGET_PROPERTY:${lib},COMPILE_DEFINITIONS>,EXCLUDE,^$>")
  file(GENERATE OUTPUT ${rsp} CONTENT
       "$<$<BOOL:${incs}>:-I$<JOIN:${incs},\n-I>>\n$<$<BOOL:${defs}>:-D$<JOIN:${defs},\n-D>>\n")
  # For the fuzzer's own source, compiled with -Werror: only the project root is -I, the
  # rest (OpenCV, generated DDS types, ...) -isystem, as in the g++ build.
  set(own "$<FILTER:${incs},INCLUDE,^${PROJECT_SOURCE_DIR}/?$>")
  set(other "$<FILTER:${incs},EXCLUDE,^${PROJECT_SOURCE_DIR}/?$>")
  file(GENERATE OUTPUT ${out_dir}/${lib}.fuzzer.rsp CONTENT
       "$<$<BOOL:${own}>:-I$<JOIN:${own},\n-I>>\n$<$<BOOL:${other}>:-isystem$<JOIN:${other},\n-isystem>>\n$<$<BOOL:${defs}>:-D$<JOIN:${defs},\n-D>>\n")
  set(objects "")
  foreach(src IN LISTS sources)
    if(NOT src MATCHES "\\.(cpp|cxx|cc)$")
      continue()
    endif()
    if(NOT IS_ABSOLUTE ${src})
      set(src ${source_dir}/${src})
    endif()
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${src})
    if(rel MATCHES "^\\.\\.")
      file(RELATIVE_PATH rel ${PROJECT_BINARY_DIR} ${src})
    endif()
    set(obj ${out_dir}/${lib}/${rel}.o)
    get_filename_component(obj_dir ${obj} DIRECTORY)
    file(MAKE_DIRECTORY ${obj_dir})
    # Warnings are the g++ build's gate (-Werror there); clang's extra ones are shown only.
    add_custom_command(
      OUTPUT ${obj}
      COMMAND ${CMAKE_CXX_COMPILER_LAUNCHER} ${TWEEZERS_CLANGXX} @${rsp} ${TWEEZERS_FUZZ_FLAGS}
              -fsanitize=fuzzer-no-link -Wall -Wextra -MD -MF ${obj}.d -c ${src} -o ${obj}
      DEPENDS ${src} ${rsp}
      DEPFILE ${obj}.d
      COMMENT "clang++ (fuzz) ${rel}"
      VERBATIM)
    list(APPEND objects ${obj})
  endforeach()
  set(archive ${out_dir}/lib${lib}.a)
  add_custom_command(
    OUTPUT ${archive}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${archive}
    COMMAND ${CMAKE_AR} qcs ${archive} ${objects}
    DEPENDS ${objects}
    COMMENT "fuzz archive lib${lib}.a"
    VERBATIM)
  add_custom_target(fuzz_lib_${lib} DEPENDS ${archive})
  # The g++ target first: it generates what the sources include (e.g. the DDS types).
  add_dependencies(fuzz_lib_${lib} ${lib})
  set_property(TARGET fuzz_lib_${lib} PROPERTY ARCHIVE ${archive})
endfunction()

# tweezers_add_fuzzer(NAME <fuzz_x> SOURCES ... [LIBS <project libraries>]
#                     [SYSTEM <imported targets or -l flags>] [CORPUS <dir>] [DICT <file>]
#                     [TIME <s>] [DEFINES ...] [ENV VAR=value ...])
# Builds the fuzzer (in ALL) and, with tests, a ctest entry (label fuzz) that runs it for
# TIME seconds on the committed CORPUS (default ./corpus) plus a scratch corpus in the
# build tree, where the inputs it discovers go; crashes are written next to the binary.
function(tweezers_add_fuzzer)
  cmake_parse_arguments(A "" "NAME;CORPUS;DICT;TIME" "SOURCES;LIBS;SYSTEM;DEFINES;ENV" ${ARGN})
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/${A_NAME})
  set(archives "")
  set(lib_targets "")
  set(rsp_flags "")
  set(rsp_files "")
  foreach(lib IN LISTS A_LIBS)
    tweezers_fuzz_library(${lib})
    get_target_property(archive fuzz_lib_${lib} ARCHIVE)
    list(APPEND archives ${archive})
    list(APPEND lib_targets fuzz_lib_${lib})
    list(APPEND rsp_flags @${PROJECT_BINARY_DIR}/fuzz/lib/${lib}.fuzzer.rsp)
    list(APPEND rsp_files ${PROJECT_BINARY_DIR}/fuzz/lib/${lib}.fuzzer.rsp)
  endforeach()
  set(system "")
  foreach(s IN LISTS A_SYSTEM)
    if(TARGET ${s})
      list(APPEND system $<TARGET_LINKER_FILE:${s}>)
    else()
      list(APPEND system ${s})
    endif()
  endforeach()
  set(defines "")
  foreach(d IN LISTS A_DEFINES)
    list(APPEND defines -D${d})
  endforeach()
  set(sources "")
  foreach(src IN LISTS A_SOURCES)
    list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  endforeach()
  # The fuzzer's own sources are few and small: compiled and linked in one step, -Werror.
  add_custom_command(
    OUTPUT ${exe}
    COMMAND ${TWEEZERS_CLANGXX} ${rsp_flags} -I${PROJECT_SOURCE_DIR} ${defines}
            ${TWEEZERS_FUZZ_FLAGS} -fsanitize=fuzzer -Wall -Wextra -Werror ${sources}
            -Wl,--start-group ${archives} -Wl,--end-group ${system} -lpthread -o ${exe}
    DEPENDS ${sources} ${archives} ${rsp_files}
    COMMENT "clang++ libFuzzer: ${A_NAME}"
    VERBATIM)
  add_custom_target(${A_NAME} ALL DEPENDS ${exe})
  if(lib_targets)
    add_dependencies(${A_NAME} ${lib_targets})
  endif()
  if(NOT TWEEZERS_BUILD_TESTS)
    return()
  endif()
  if(NOT A_CORPUS)
    set(A_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
  endif()
  if(NOT A_TIME)
    set(A_TIME ${TWEEZERS_FUZZ_TIME})
  endif()
  set(dict "")
  if(A_DICT)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${A_DICT})
  endif()
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME ${A_NAME}
    COMMAND ${exe} -max_total_time=${A_TIME} -rss_limit_mb=2048 -timeout=10
            -print_final_stats=1 ${dict} -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
            ${scratch} ${A_CORPUS})
  math(EXPR timeout "${A_TIME} * 4 + 60")
  set_tests_properties(${A_NAME} PROPERTIES TIMEOUT ${timeout} LABELS fuzz
    ENVIRONMENT "TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR};${A_ENV}")
endfunction()
