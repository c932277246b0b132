#include "runtime/observer.hpp"

namespace tweezers::runtime {

EntityOverrides observer_overrides(const std::string& topic, Role role, bool every_sample,
                                   bool track_liveliness) {
  EntityOverrides o;
  if (topic != topics::kFrame) o.data_sharing = false;
  if (!every_sample && (role == Role::kCommand || role == Role::kStatus)) o.reliable = false;
  o.track_liveliness = track_liveliness;
  return o;
}

}  // namespace tweezers::runtime
