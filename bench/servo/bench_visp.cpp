// ViSP's vpServo::computeControlLaw on the servo's task size, for bench_servo. Its own
// translation unit compiled as C++17: ViSP 3.5's headers (Debian 12) use template-id
// constructors, which C++20 refuses.
#include <benchmark/benchmark.h>

#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

namespace {

// The same task in ViSP: one image point (2 rows), its interaction matrix times a 6 x N
// robot Jacobian, pseudo-inverse by SVD, v = -lambda J^+ e.
void BM_VispComputeControlLaw(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(30.0);
  vpFeaturePoint p, pd;
  p.buildFrom(0.05, -0.02, 0.5);
  pd.buildFrom(0.0, 0.0, 0.5);
  task.addFeature(p, pd);
  task.set_cVe(vpVelocityTwistMatrix());
  vpMatrix eJe(6, static_cast<unsigned>(n));
  for (unsigned r = 0; r < 6; ++r) {
    for (unsigned c = 0; c < static_cast<unsigned>(n); ++c) {
      eJe[r][c] = 0.1 * (1.0 + r) * (c % 3 == 0 ? 1.0 : -0.5) + 0.01 * c;
    }
  }
  task.set_eJe(eJe);
  double x = 0.05;
  for (auto _ : state) {
    x += 1e-9;
    p.set_x(x);
    vpColVector v = task.computeControlLaw();
    benchmark::DoNotOptimize(v.data);
  }
}
BENCHMARK(BM_VispComputeControlLaw)->Arg(4)->Arg(11);

}  // namespace
