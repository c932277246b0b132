#pragma once
// How a process that watches the pipeline (the monitor, the trial runner) reads a topic
// without loading it or being put at risk by it.
#include <string>

#include "runtime/node.hpp"
#include "runtime/role.hpp"

namespace tweezers::runtime {

// - Not by data-sharing, except camera/frame: Fast DDS 2.9.1 unmaps a data-sharing
//   writer's segment when the writer goes away, also under a take that is reading a sample
//   from it (a SIGSEGV in the reader as the writer's process exits). An observer outlives
//   the nodes it watches and needs no zero copy for small messages, so those come by the
//   transport into its own history; frames (1.3 MB) still come by data-sharing.
// - Best effort on the reliable roles (commands, status) unless every_sample: a reliable
//   reader would make the pipeline's reliable writers keep history, heartbeat and repair
//   for it. Diagnostics and events, rare and wanted whole, stay reliable.
// - track_liveliness: false spares the observer's timer thread a wake-up per sample when
//   it reports no liveliness (EntityOverrides::track_liveliness).
// The deadline and the depth are the caller's to add.
EntityOverrides observer_overrides(const std::string& topic, Role role, bool every_sample,
                                   bool track_liveliness);

}  // namespace tweezers::runtime
