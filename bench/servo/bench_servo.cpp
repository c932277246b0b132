// One servo control cycle (image Jacobian from model/, weighted damped pseudo-inverse,
// law, null space, saturation, strategy and grasp logic) and its parts; beside it, ViSP's
// vpServo::computeControlLaw on the same task size (bench_visp.cpp, when ViSP is
// available). Figures and the command: bench/servo/README.md.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "bench/provenance_main.hpp"
#include "model/camera.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "model/robot_model.hpp"
#include "model/tool_params.hpp"
#include "services/servo/config.hpp"
#include "services/servo/controller.hpp"
#include "services/servo/pseudo_inverse.hpp"

namespace {

using namespace tweezers;

std::string source_dir() {
  const char* dir = std::getenv("TWEEZERS_SOURCE_DIR");
  return dir != nullptr ? dir : TWEEZERS_SOURCE_DIR_FALLBACK;
}

struct Setup {
  servo::ServoConfig config;
  model::RobotModel robot;
  model::Camera camera;
  model::GripModel grip;
  static Setup load(servo::Strategy s) {
    servo::ServoConfig c =
        servo::load_servo_config_file(source_dir() + "/config/services/servo.yaml");
    c.strategy.fixed = s;
    c.grasp.timeout_s = 1e6;  // keep the grasp approaching: the full path every cycle
    c.grasp.on_target_px = 1e-6;
    return {c, model::RobotModel::from_urdf_file(c.urdf_path),
            model::Camera::from_yaml_file(c.camera_path),
            model::grip_model_from_yaml_file(c.tool_path)};
  }
};

void BM_ControlCycle(benchmark::State& state) {
  const auto strategy = static_cast<servo::Strategy>(state.range(0));
  const Setup s = Setup::load(strategy);
  servo::Controller ctl(s.config, s.robot, s.camera, s.grip);
  servo::FeaturesIn f;
  f.target = {true, 700.0, 600.0, -300.0, -900.0};
  f.tip = {true, 345.0, 772.0, 0.0, 0.0};
  servo::JointStateIn js;
  js.count = s.robot.num_actuated();
  js.q[1] = 0.05;
  js.q[6] = -0.1;
  js.grip_opening = 0.015;
  servo::CommandOut cmd;
  servo::StatusOut st;
  std::uint64_t now = 1'000'000'000;
  for (auto _ : state) {
    now += 2'000'000;
    ++f.frame_seq;
    f.exposure_ns = now - 1'000'000;
    js.stamp_ns = now;
    // Alternate the tip so the rate estimator and the law see changing data.
    f.tip.u = 345.0 + static_cast<double>(f.frame_seq % 7);
    const servo::StepResult r = ctl.step(f, js, now, cmd, st);
    if (r != servo::StepResult::kOk) {
      state.SkipWithError(servo::to_string(r));
      break;
    }
    benchmark::DoNotOptimize(cmd.qdot_d.data());
  }
  state.SetLabel(servo::to_string(strategy));
}
BENCHMARK(BM_ControlCycle)
    ->Arg(static_cast<int>(servo::Strategy::kPlane))
    ->Arg(static_cast<int>(servo::Strategy::kUpward))
    ->Arg(static_cast<int>(servo::Strategy::kDownward));

void BM_ImageJacobian(benchmark::State& state) {
  const Setup s = Setup::load(servo::Strategy::kPlane);
  model::KinematicsWorkspace ws(s.robot);
  const auto tip = s.robot.link_index("tweezers_tip");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(s.robot.num_actuated());
  Eigen::Matrix2Xd j(2, s.robot.num_actuated());
  Eigen::Vector2d uv;
  for (auto _ : state) {
    q(1) += 1e-9;
    benchmark::DoNotOptimize(
        model::image_jacobian(s.camera, s.robot, ws, q, {0.0, 0.015}, tip, j, &uv));
  }
}
BENCHMARK(BM_ImageJacobian);

void BM_WeightedDampedPinv(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  servo::TaskMat j = servo::TaskMat::Random(2, n) * 1000.0;
  servo::JointVec w = servo::JointVec::Constant(n, 20.0);
  servo::PinvWorkspace ws;
  servo::TaskVec xidot(2);
  xidot << 100.0, -50.0;
  servo::JointVec zero = servo::JointVec::Zero(n), qdot;
  for (auto _ : state) {
    j(0, 0) += 1e-9;
    benchmark::DoNotOptimize(servo::weighted_damped_pinv(j, w, {500.0, 2000.0}, ws));
    servo::resolve(ws, w, xidot, zero, qdot);
    benchmark::DoNotOptimize(qdot.data());
  }
}
BENCHMARK(BM_WeightedDampedPinv)->Arg(4)->Arg(11);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
