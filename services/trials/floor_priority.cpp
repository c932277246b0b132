#include "services/trials/floor_priority.hpp"

#include <algorithm>

#include "common/launch_spec.hpp"

namespace tweezers::trials {

int top_rt_priority(const std::string& launch_file) {
  int top = 0;
  for (const auto& p : launch::load_launch_file(launch_file).processes) {
    if (p.enabled) top = std::max(top, p.rt_priority);
  }
  return top;
}

}  // namespace tweezers::trials
