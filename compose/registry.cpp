#include "compose/registry.hpp"

#include "services/frame_grabber/component.hpp"
#include "services/servo/component.hpp"
#include "services/tracker/component.hpp"
#include "sim/node/component.hpp"

namespace tweezers::compose {

const std::vector<Component>& components() {
  static const std::vector<Component> all{
      {"tweezers-frame-grabber", &frame_grabber::frame_grabber_component},
      {"tweezers-servo", &servo::servo_component},
      {"tweezers-sim", &sim::sim_component},
      {"tweezers-tracker", &tracker::tracker_component}};
  return all;
}

const Component* find_component(std::string_view executable) {
  for (const auto& c : components()) {
    if (c.executable == executable) return &c;
  }
  return nullptr;
}

std::string component_names() {
  std::string out;
  for (const auto& c : components()) {
    if (!out.empty()) out += ", ";
    out += c.executable;
  }
  return out;
}

}  // namespace tweezers::compose
