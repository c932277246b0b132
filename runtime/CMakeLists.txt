tweezers_add_library(NAME runtime
  SOURCES role.cpp deadlines.cpp health.cpp housekeeping.cpp listeners.cpp node.cpp loop.cpp
    receive_threads.cpp polled_reader.cpp
    observer.cpp
    shutdown.cpp options.cpp
    fault_transport.cpp security.cpp security_check.cpp shared_memory.cpp shm_first_udp.cpp
    participant_log.cpp
    lifecycle.cpp lockstep_clock.cpp state_mutex.cpp teardown_deadline.cpp
  PUBLIC_DEPS tweezers::msgs tweezers::common fastrtps fastcdr Threads::Threads
  PRIVATE_DEPS OpenSSL::Crypto tinyxml2::tinyxml2)

tweezers_add_executable(NAME tweezers-roundtrip SOURCES tools/roundtrip_main.cpp
  DEPS tweezers::runtime)
