// Development tool: runs the servo against sim/world for a range of seeds and prints
// each trial's outcome (no DDS, no tracker). Usage: servo_sim_lab SCENARIO N [SEED0] [NOISE_PX]
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "tests/servo/sim_loop.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENARIO N [SEED0] [NOISE_PX]\n", argv[0]);
    return 2;
  }
  const std::string src = TWEEZERS_SOURCE_DIR_FALLBACK;
  using namespace tweezers;
  const char* servo_yaml = std::getenv("LAB_SERVO_YAML");
  servo::testing::SimLoop loop(
      {servo_yaml != nullptr ? std::string(servo_yaml) : src + "/config/services/servo.yaml",
       src + "/config/services/sim.yaml",
       std::string(argv[1]).find('/') != std::string::npos
           ? std::string(argv[1])
           : src + "/config/scenarios/" + argv[1] + ".yaml"});
  const int n = std::atoi(argv[2]);
  const std::uint64_t seed0 = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  const double noise = argc > 4 ? std::atof(argv[4]) : 0.0;
  if (std::getenv("LAB_TRACE") != nullptr) loop.trace = stdout;
  std::map<std::string, int> counts;
  for (int i = 0; i < n; ++i) {
    const auto r = loop.run(seed0 + static_cast<std::uint64_t>(i), noise);
    const std::string o(sim::outcome_name(r.outcome));
    ++counts[o];
    std::printf(
        "seed %llu %-8s strategy %s grasp %s '%s' close_at %.4f rel %.3f passive %.3f tip_vz@level "
        "%.3f grain %.3f near_rel %.3f\n",
        static_cast<unsigned long long>(seed0 + static_cast<std::uint64_t>(i)), o.c_str(),
        servo::to_string(r.strategy), servo::to_string(r.grasp), r.reason.c_str(), r.closed_at_s,
        r.rel_speed, r.max_passive, r.tip_vz_at_level, r.grain_vz_at_level, r.closest_rel_speed);
  }
  for (const auto& [k, v] : counts) std::printf("%s: %d\n", k.c_str(), v);
  return 0;
}
