#pragma once
// A node that shares no memory with other processes (NodeOptions::shared_memory = false):
// its participant's transports are its UDPv4 ones only (no SHM transport), and its
// writers and readers have data-sharing off, so every sample to or from it goes by
// loopback UDP.
//
// Why a node would: Fast DDS 2.9.1's shared-memory paths lock boost::interprocess mutexes
// that live in shared segments, which both ends lock: a data-sharing writer locks the
// reader's notification mutex on every write, the reader's listener thread locks it to
// wait, and the SHM transport does the same with a port's mutex. A process SIGKILLed
// while it holds one leaves it locked for good (Boost 1.74's mutexes are not robust), so
// every later lock by a live peer waits out Fast DDS's 1 s lock timeout and throws: a
// write() stalls its caller 1 s per call until the dead peer's participant lease expires,
// and in the data-sharing listener thread nothing catches it and the process terminates.
// UDP shares no lock between processes: a dead peer costs only the datagrams sent to it.
// docs/design/process-supervision.md ("A peer's death and shared memory") has the
// evidence.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace tweezers::runtime {

// Keeps the participant's non-SHM user transports (the profile's UDPv4 one), or adds a
// default UDPv4 transport when none is left, and turns the built-in transports off.
void drop_shared_memory_transport(eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace tweezers::runtime
