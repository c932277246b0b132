#include "runtime/role.hpp"

namespace tweezers::runtime {

const char* role_name(Role role) noexcept {
  switch (role) {
    case Role::kFrames:
      return "frames";
    case Role::kFeatures:
      return "features";
    case Role::kState:
      return "state";
    case Role::kCommand:
      return "command";
    case Role::kStatus:
      return "status";
    case Role::kDiagnostics:
      return "diagnostics";
    case Role::kEvents:
      return "events";
  }
  return "unknown";
}

}  // namespace tweezers::runtime
