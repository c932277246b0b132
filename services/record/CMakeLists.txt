# services/record: the MCAP writer and reader (tweezers::mcap, no DDS), the topic catalog
# (types, roles, stamps, the embedded IDL), tweezers-record and tweezers-replay.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TWEEZERS_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(TWEEZERS_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)

tweezers_add_library(NAME mcap
  SOURCES mcap_bytes.cpp compression.cpp file_out.cpp mcap_chunk.cpp mcap_writer.cpp mcap_reader.cpp
          record_queue.cpp record_sink.cpp thread_priority.cpp
  PUBLIC_DEPS Threads::Threads
  PRIVATE_DEPS PkgConfig::TWEEZERS_ZSTD PkgConfig::TWEEZERS_LZ4 ZLIB::ZLIB)

# The IDL text, embedded at configure time (re-run when the IDL changes).
set(idl_file ${PROJECT_SOURCE_DIR}/idl/tweezers.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl_file})
file(READ ${idl_file} IDL_TEXT)
set(idl_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
configure_file(idl_text.hpp.in ${idl_gen}/services/record/idl_text.hpp @ONLY)

tweezers_add_library(NAME record_catalog
  SOURCES catalog.cpp record_options.cpp
  PUBLIC_DEPS tweezers::runtime tweezers::msgs tweezers::common)
target_include_directories(tweezers_record_catalog PRIVATE ${idl_gen})

tweezers_add_executable(NAME tweezers-record SOURCES record_main.cpp
  DEPS tweezers::mcap tweezers::record_catalog tweezers::runtime)

tweezers_add_library(NAME replay_order SOURCES lockstep_queue.cpp
  PUBLIC_DEPS tweezers::record_catalog)
tweezers_add_executable(NAME tweezers-replay SOURCES replay_main.cpp
  DEPS tweezers::mcap tweezers::record_catalog tweezers::replay_order tweezers::runtime)
