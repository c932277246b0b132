#pragma once
// Fault injection for tests and drills: a participant whose outgoing packets go through
// Fast DDS's own fault-injecting transport (test_UDPv4Transport), which drops a share of
// the DATA submessages it sends. Off unless asked for ($TWEEZERS_FAULT_DROP_PERCENT, or
// NodeOptions::fault set by hand); a participant under it says so loudly at start-up.
//
// What changes for that participant:
// - its transports are that one UDPv4 transport only: no shared memory, which would
//   carry the traffic to same-host peers past the dropping transport;
// - its writers have data-sharing off, for the same reason. Its readers keep their
//   profile: the transport drops on send, so a reader's incoming traffic is dropped (or
//   not) by the sender's transport whatever the path, and a faulted tracker still takes
//   1.3 MB frames zero-copy instead of 650 MB/s of loopback UDP.
// Fast DDS drops every (100 / percent)-th DATA submessage it sends, counted per
// transport (not random), user topics and liveliness (WLP) alike; participant and
// endpoint discovery (SPDP, SEDP) are never dropped, so a faulted node still matches.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include <string>

#include "common/log.hpp"

namespace tweezers::runtime {

struct FaultOptions {
  int drop_data_percent = 0;  // [0, 100]; 0 = no fault injection
  bool active() const { return drop_data_percent > 0; }
};

// $TWEEZERS_FAULT_DROP_PERCENT (unset or empty: off). Throws std::invalid_argument
// naming the variable when it is not an integer in [0, 100].
FaultOptions fault_options_from_env();

// Replaces the participant's transports when f is active and logs that this is a
// fault-injection run. Throws std::invalid_argument on a percent outside [0, 100].
void apply_fault_transport(const FaultOptions& f, const std::string& node,
                           eprosima::fastdds::dds::DomainParticipantQos& qos, common::Logger& log);

// Turns data-sharing off on a writer of a participant under fault injection.
void apply_fault_writer_qos(const FaultOptions& f, eprosima::fastdds::dds::DataWriterQos& qos);

}  // namespace tweezers::runtime
