# What tests share (README.md). The allocation counter is an object library, so its
# replacement allocators are always linked in whole (a static archive would drop them).
add_library(tweezers_test_alloc_counter OBJECT alloc_counter.cpp)
add_library(tweezers::test_alloc_counter ALIAS tweezers_test_alloc_counter)
target_include_directories(tweezers_test_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tweezers_test_alloc_counter PRIVATE tweezers_warnings)

tweezers_add_test(NAME test_support SOURCES test_alloc_counter.cpp test_temp_dir.cpp
  DEPS tweezers::test_alloc_counter LABELS unit)
