#include "services/trials/run_results.hpp"

namespace tweezers::trials {

bool wants_trial(int trials, double duration_s, std::size_t scenarios, int index,
                 double elapsed_s) {
  if (duration_s > 0.0) return elapsed_s < duration_s / static_cast<double>(scenarios);
  return index < trials;
}

}  // namespace tweezers::trials
