// Per-call cost of the model on the control path, for the full 11-joint hand: forward
// kinematics of the tip, its 3xN Jacobian, the 2xN image Jacobian and its pseudo-inverse
// (Eqs. 7-8), and the grip analysis. Results: README.md beside this file.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "bench/provenance_main.hpp"
#include "model/grip.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "model/tool_params.hpp"

namespace {

namespace model = tweezers::model;

std::string source_path(const std::string& relative) {
  const char* root = std::getenv("TWEEZERS_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/" + relative;
}

struct Fixture {
  model::RobotModel robot =
      model::RobotModel::from_urdf_file(source_path("config/robot/hand.urdf"));
  model::Camera camera = model::Camera::from_yaml_file(source_path("config/camera/camera.yaml"));
  model::GripModel grip =
      model::grip_model_from_yaml_file(source_path("config/robot/tweezers.yaml"));
  model::KinematicsWorkspace ws{robot};
  model::LinkIndex tip = robot.link_index("tweezers_tip");
  Eigen::VectorXd q = Eigen::VectorXd::Constant(robot.num_actuated(), 0.05);
  model::PassiveState passive{0.1, 0.01};
  Eigen::Matrix3Xd jp{3, robot.num_actuated()};
  Eigen::Matrix2Xd ji{2, robot.num_actuated()};
  Eigen::MatrixX2d inv{robot.num_actuated(), 2};
};

Fixture& fixture() {
  static Fixture f;  // loaded once for all benchmarks of this binary
  return f;
}

void BM_TipForwardKinematics(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    f.q[1] += 1e-9;  // a new configuration each call
    benchmark::DoNotOptimize(model::link_position(f.robot, f.ws, f.q, f.passive, f.tip));
  }
}
BENCHMARK(BM_TipForwardKinematics);

void BM_AllLinkPoses(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    f.q[1] += 1e-9;
    benchmark::DoNotOptimize(model::update_all_poses(f.robot, f.ws, f.q, f.passive));
  }
}
BENCHMARK(BM_AllLinkPoses);

void BM_TipPositionJacobian(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    f.q[1] += 1e-9;
    benchmark::DoNotOptimize(model::position_jacobian(f.robot, f.ws, f.q, f.passive, f.tip, f.jp));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TipPositionJacobian);

void BM_ImageJacobianAndPseudoInverse(benchmark::State& state) {
  auto& f = fixture();
  Eigen::Vector2d uv;
  for (auto _ : state) {
    f.q[1] += 1e-9;
    benchmark::DoNotOptimize(
        model::image_jacobian(f.camera, f.robot, f.ws, f.q, f.passive, f.tip, f.ji, &uv));
    benchmark::DoNotOptimize(model::damped_pseudo_inverse(f.ji, 1e-3, f.inv));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ImageJacobianAndPseudoInverse);

void BM_GripAnalysisAndWindows(benchmark::State& state) {
  auto& f = fixture();
  model::ToolLoad load{0.12, 3e-3, -3e-3};
  for (auto _ : state) {
    load.normal_moment += 1e-12;
    benchmark::DoNotOptimize(model::analyze_grip(f.grip, 3.0, load));
    benchmark::DoNotOptimize(model::soft_finger_window(f.grip, load));
  }
}
BENCHMARK(BM_GripAnalysisAndWindows);

}  // namespace

TWEEZERS_BENCHMARK_MAIN();
