// The per-cycle path (FK, Jacobian, image Jacobian, pseudo-inverse, grip analysis) must not
// allocate: this binary counts every operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>

#include "model/grip.hpp"
#include "model/image_jacobian.hpp"
#include "model/kinematics.hpp"
#include "test_paths.hpp"

// Eigen allocates with std::malloc, not operator new, so malloc itself is counted (glibc lets
// the executable interpose it and exports its own as __libc_*); operator new goes through
// malloc in libstdc++.
namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer malloc is ASan's: memory from an interposed __libc_malloc would be
// freed by ASan's free. ASan reports every allocation to a hook instead (declared here:
// GCC ships no sanitizer/allocator_interface.h; libasan exports it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void ignore_free(const volatile void*) {}  // ASan refuses to install a null hook
[[maybe_unused]] const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif

namespace tweezers::model {
namespace {

// The counter must see what it is meant to catch, or the test below proves nothing.
TEST(NoAllocation, CounterSeesEigenAndNew) {
  const long before = g_allocations.load();
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(8, 8);
  auto p = std::make_unique<int>(3);
  EXPECT_GE(g_allocations.load() - before, 2);
  EXPECT_TRUE(std::isfinite(m.sum() + *p));
}

TEST(NoAllocation, PerCycleCallsAllocateNothing) {
  const RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  const Camera camera = Camera::from_yaml_file(test::source_path("config/camera/camera.yaml"));
  const GripModel grip{FingerSkin(1.14e6, 0.008, 0.003), TranslationalFriction{0.8, 0.6},
                       TweezersSpring(300.0, 4.0, 0.015)};
  KinematicsWorkspace ws(robot);
  const LinkIndex tip = robot.link_index("tweezers_tip");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_actuated());
  Eigen::Matrix3Xd jp(3, robot.num_actuated());
  Eigen::Matrix2Xd ji(2, robot.num_actuated());
  Eigen::MatrixX2d inv(robot.num_actuated(), 2);
  Eigen::Matrix<double, 3, 2> jpass;
  Eigen::Vector2d uv;
  double sink = 0.0;

  const long before = g_allocations.load();
  for (int step = 0; step < 1000; ++step) {
    q[1] = 1e-4 * step;
    const PassiveState passive{1e-4 * step, 0.01};
    ASSERT_TRUE(position_jacobian(robot, ws, q, passive, tip, jp));
    ASSERT_TRUE(passive_jacobian(robot, ws, q, passive, tip, jpass));
    ASSERT_TRUE(image_jacobian(camera, robot, ws, q, passive, tip, ji, &uv));
    ASSERT_TRUE(damped_pseudo_inverse(ji, 1e-3, inv));
    ASSERT_TRUE(update_all_poses(robot, ws, q, passive));
    sink += link_position(robot, ws, q, passive, tip).x();
    const ToolLoad load{0.1, 2e-3, 2e-3};
    sink += analyze_grip(grip, 3.0, load).max_moment + soft_finger_window(grip, load).lower;
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace tweezers::model
