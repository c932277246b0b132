#include "services/trials/run_configs.hpp"

#include <algorithm>
#include <filesystem>

#include "common/launch_spec.hpp"

namespace tweezers::trials {

std::vector<std::string> run_config_files(const std::string& launch_file, const std::string& qos) {
  std::vector<std::string> files;
  const auto add = [&files](const std::string& f) {
    if (!f.empty() && std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  std::error_code ec;
  if (!launch_file.empty() && std::filesystem::is_regular_file(launch_file, ec)) {
    add(launch_file);
    try {
      const launch::LaunchSpec spec = launch::load_launch_file(launch_file);
      add(spec.qos);
      for (const auto& p : spec.processes) {
        if (p.enabled) add(p.config);
      }
    } catch (const std::exception&) {
      // The launcher reports a bad launch file itself; provenance lists what it can.
    }
  }
  add(qos);
  return files;
}

}  // namespace tweezers::trials
