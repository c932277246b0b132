#pragma once
// Root mean square of 2-D image errors, as the tracker benchmarks report them.
#include <cmath>

namespace tweezers::bench {

struct Rms {
  double sq = 0;
  int n = 0;
  void add(double du, double dv) {
    sq += du * du + dv * dv;
    ++n;
  }
  double value() const { return n > 0 ? std::sqrt(sq / n) : std::nan(""); }
};

}  // namespace tweezers::bench
