# One shape for every component, so each folder's CMakeLists.txt stays a few lines
# (the idea of iceoryx's iox_add_library): a library with a namespaced alias, its
# include root, the project's warnings, and install/export rules.
include_guard(GLOBAL)
include(GNUInstallDirs)

# While several people work in one tree, a component's CMakeLists.txt can name a source
# that is not written yet. -DTWEEZERS_SKIP_INCOMPLETE=ON turns that into a warning that
# skips the target (developer builds only); by default it stays a hard error.
option(TWEEZERS_SKIP_INCOMPLETE "Skip executables/tests whose sources are missing" OFF)
function(tweezers_sources_present out)
  set(${out} TRUE PARENT_SCOPE)
  if(NOT TWEEZERS_SKIP_INCOMPLETE)
    return()
  endif()
  if(NOT ARGN)
    set(${out} FALSE PARENT_SCOPE)
  endif()
  foreach(src IN LISTS ARGN)
    if(NOT IS_ABSOLUTE ${src})
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
    if(NOT EXISTS ${src})
      message(WARNING "skipping a target in ${CMAKE_CURRENT_SOURCE_DIR}: ${src} is missing")
      set(${out} FALSE PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

# tweezers_add_library(NAME <name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...]
#                      [INCLUDE_ROOT <dir>])
# Creates tweezers_<name> with alias tweezers::<name>. Headers are included as
# "<folder>/<file>.hpp" relative to INCLUDE_ROOT (default: the project root).
function(tweezers_add_library)
  cmake_parse_arguments(A "" "NAME;INCLUDE_ROOT" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT A_NAME)
    message(FATAL_ERROR "tweezers_add_library: NAME is required")
  endif()
  set(target tweezers_${A_NAME})
  if(A_SOURCES)
    add_library(${target} STATIC ${A_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(tweezers::${A_NAME} ALIAS ${target})
  if(NOT A_INCLUDE_ROOT)
    set(A_INCLUDE_ROOT ${PROJECT_SOURCE_DIR})
  endif()
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${A_INCLUDE_ROOT}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tweezers>)
  target_compile_features(${target} ${scope} cxx_std_20)
  if(A_SOURCES)
    target_link_libraries(${target} PUBLIC ${A_PUBLIC_DEPS} PRIVATE ${A_PRIVATE_DEPS} $<BUILD_INTERFACE:tweezers_warnings>)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    target_link_libraries(${target} INTERFACE ${A_PUBLIC_DEPS})
  endif()
  install(TARGETS ${target} EXPORT tweezersTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# tweezers_add_executable(NAME <exe> SOURCES ... DEPS ...): an installed tool in bin/.
function(tweezers_add_executable)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  tweezers_sources_present(present ${A_SOURCES})
  if(NOT present)
    return()
  endif()
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} tweezers_warnings)
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS ${A_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# tweezers_add_test(NAME <test> SOURCES ... DEPS ... [LABELS ...] [TIMEOUT s]): a GoogleTest
# binary registered with ctest. LABELS ci_required: CI fails when the test skips. Tests that open DDS participants take their domain id
# from TWEEZERS_TEST_DOMAIN (and may use the next id too), which ctest sets uniquely per
# test so they can run in parallel.
# Two domains per test (the test's and the next). Ids stay at or below 100: from about
# 101 up, Fast DDS's well-known ports (7400 + 250 * domain + ...) fall inside Linux's
# ephemeral range (32768-60999), where any process's outgoing socket may already hold them.
# Two build trees whose suites run at the same time on one host must not share ids: give
# the second a TWEEZERS_TEST_DOMAIN_BASE of its own (it may then go above 100, at the risk
# above).
set(TWEEZERS_TEST_DOMAIN_BASE 1 CACHE STRING "first DDS domain id the tests take")
set_property(GLOBAL PROPERTY TWEEZERS_NEXT_DOMAIN ${TWEEZERS_TEST_DOMAIN_BASE})
function(tweezers_take_domain out)
  get_property(domain GLOBAL PROPERTY TWEEZERS_NEXT_DOMAIN)
  set(limit 99)
  if(TWEEZERS_TEST_DOMAIN_BASE GREATER 1)
    set(limit 231)
  endif()
  if(domain GREATER limit)
    message(FATAL_ERROR "out of DDS domain ids for tests (ids above 100 collide with ephemeral ports)")
  endif()
  math(EXPR next "${domain} + 2")
  set_property(GLOBAL PROPERTY TWEEZERS_NEXT_DOMAIN ${next})
  set(${out} ${domain} PARENT_SCOPE)
endfunction()
function(tweezers_add_test)
  # DDS: the test talks DDS and gets its own pair of domain ids in TWEEZERS_TEST_DOMAIN
  # (there are only ~50 pairs below the ephemeral port range, so other tests take none).
  cmake_parse_arguments(A "DDS" "NAME;TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  tweezers_sources_present(present ${A_SOURCES})
  if(NOT present)
    return()
  endif()
  add_executable(${A_NAME} ${A_SOURCES})
  target_link_libraries(${A_NAME} PRIVATE ${A_DEPS} GTest::gtest_main GTest::gmock tweezers_warnings)
  # Tests include what they share as "tests/support/..." (tests/support/README.md).
  target_include_directories(${A_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${A_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${A_NAME} COMMAND ${A_NAME})
  set(domain_env "")
  if(A_DDS)
    tweezers_take_domain(domain)
    set(domain_env "TWEEZERS_TEST_DOMAIN=${domain};")
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  # GoogleTest prints "[  SKIPPED ]" for a GTEST_SKIP: ctest then reports the test as
  # Skipped, not Passed (scripts/test.sh counts them; label ci_required makes CI fail on it).
  set_tests_properties(${A_NAME} PROPERTIES
    TIMEOUT ${A_TIMEOUT}
    LABELS "${A_LABELS}"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
    ENVIRONMENT "${domain_env}TWEEZERS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TWEEZERS_BIN_DIR=${PROJECT_BINARY_DIR}/bin;FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/config/qos/tweezers.xml")
endfunction()
