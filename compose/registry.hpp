#pragma once
// The components a composed process can run: each node's own entry (its main() body),
// by the executable it stands for. The only place that knows every node.
#include <string>
#include <string_view>
#include <vector>

#include "runtime/shutdown.hpp"

namespace tweezers::compose {

using ComponentEntry = int (*)(int argc, char** argv, runtime::ShutdownSignal& shutdown);

struct Component {
  std::string_view executable;  // "tweezers-sim"
  ComponentEntry entry;
};

const std::vector<Component>& components();
// nullptr when no component stands for that executable.
const Component* find_component(std::string_view executable);
// "tweezers-servo, tweezers-sim, tweezers-tracker", for messages.
std::string component_names();

}  // namespace tweezers::compose
