#pragma once
// The configuration files a trial run reads, for the report's provenance: the launch
// file, the QoS profiles and each enabled process's --config.
#include <string>
#include <vector>

namespace tweezers::trials {

// launch_file may be missing (--attach to a pipeline started elsewhere): then only qos.
// Files named twice are listed once.
std::vector<std::string> run_config_files(const std::string& launch_file, const std::string& qos);

}  // namespace tweezers::trials
