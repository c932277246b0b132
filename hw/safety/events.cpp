#include "hw/safety/events.hpp"

namespace tweezers::hw::safety {

std::string_view to_string(Event e) noexcept {
  switch (e) {
    case Event::kAccepted:
      return "cmd_accepted";
    case Event::kRejectedNonFinite:
      return "cmd_rejected_non_finite";
    case Event::kRejectedRange:
      return "cmd_rejected_range";
    case Event::kRejectedCount:
      return "cmd_rejected_count";
    case Event::kRejectedModelHash:
      return "cmd_rejected_model_hash";
    case Event::kRejectedMode:
      return "cmd_rejected_mode";
    case Event::kIgnoredStale:
      return "cmd_ignored_stale";
    case Event::kIgnoredFuture:
      return "cmd_ignored_future";
    case Event::kIgnoredOutOfOrder:
      return "cmd_ignored_out_of_order";
    case Event::kIgnoredEstop:
      return "cmd_ignored_estop";
    case Event::kNewIncarnation:
      return "cmd_new_incarnation";
    case Event::kSeqResync:
      return "cmd_seq_resync";
    case Event::kClampedPosition:
      return "clamped_position";
    case Event::kClampedVelocity:
      return "clamped_velocity";
    case Event::kClampedAcceleration:
      return "clamped_acceleration";
    case Event::kDeadlineHold:
      return "deadline_hold";
    case Event::kEstopEngaged:
      return "estop_engaged";
    case Event::kEstopRearmed:
      return "estop_rearmed";
    case Event::kControllerSilent:
      return "controller_silent";
    case Event::kControllerRecovered:
      return "controller_recovered";
    case Event::kProbeSent:
      return "probe_sent";
    case Event::kStateRejected:
      return "state_rejected";
    case Event::kCount_:
      break;
  }
  return "unknown";
}

}  // namespace tweezers::hw::safety
