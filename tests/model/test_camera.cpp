// Pinhole projection, its Jacobian, back-projection, the YAML loader's refusals, and the
// image Jacobian of Eq. 7 with its pseudo-inverse.
#include <gtest/gtest.h>

#include <random>

#include "common/config.hpp"
#include "model/camera.hpp"
#include "model/image_jacobian.hpp"
#include "model/model_error.hpp"
#include "test_paths.hpp"

namespace tweezers::model {
namespace {

Camera project_camera() {
  return Camera::from_yaml_file(test::source_path("config/camera/camera.yaml"));
}

TEST(Camera, FramesOfDocsFramesMd) {
  const Camera camera = project_camera();
  const Eigen::Vector3d centre = camera.centre();
  // A point straight ahead projects onto the principal point.
  const Eigen::Vector2d uv = camera.project(Eigen::Vector3d(centre.x(), 0.0, centre.z()));
  EXPECT_NEAR(uv.x(), camera.intrinsics().cx, 1e-9);
  EXPECT_NEAR(uv.y(), camera.intrinsics().cy, 1e-9);
  // u grows with x, v grows downward (with -z).
  const Eigen::Vector2d right = camera.project(Eigen::Vector3d(centre.x() + 0.01, 0.0, centre.z()));
  const Eigen::Vector2d up = camera.project(Eigen::Vector3d(centre.x(), 0.0, centre.z() + 0.01));
  EXPECT_GT(right.x(), uv.x());
  EXPECT_LT(up.y(), uv.y());
  EXPECT_NEAR(camera.depth(Eigen::Vector3d(0.0, 0.0, 0.0)), -centre.y(), 1e-12);
}

TEST(Camera, WorkAreaFillsTheImage) {
  const Camera camera = project_camera();
  const double depth = -camera.centre().y();
  const double width_m = camera.intrinsics().width * depth / camera.intrinsics().fx;
  const double height_m = camera.intrinsics().height * depth / camera.intrinsics().fy;
  EXPECT_NEAR(width_m, 0.27, 0.01);
  EXPECT_NEAR(height_m, 0.21, 0.01);
}

TEST(Camera, ProjectionJacobianMatchesFiniteDifferences) {
  const Camera camera = project_camera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-0.1, 0.25), y(-0.1, 0.1), z(-0.02, 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const Eigen::Matrix<double, 2, 3> j = camera.projection_jacobian(p);
    Eigen::Matrix<double, 2, 3> fd;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d pp = p, pm = p;
      pp[c] += 1e-6;
      pm[c] -= 1e-6;
      fd.col(c) = (camera.project(pp) - camera.project(pm)) / 2e-6;
    }
    EXPECT_LT((j - fd).norm() / j.norm(), 1e-6) << trial;
  }
}

TEST(Camera, BackProjectionInvertsProjection) {
  const Camera camera = project_camera();
  const Eigen::Vector3d p(0.1, 0.02, 0.05);
  const Eigen::Vector2d uv = camera.project(p);
  EXPECT_TRUE(camera.back_project(uv, camera.depth(p)).isApprox(p, 1e-12));
  const Eigen::Vector3d r = camera.ray(uv);
  EXPECT_NEAR(r.norm(), 1.0, 1e-12);
  EXPECT_NEAR(r.dot((p - camera.centre()).normalized()), 1.0, 1e-12);
}

TEST(Camera, PointsBehindOrTooNearAreNotProjected) {
  const Camera camera = project_camera();
  Eigen::Vector2d uv(1.0, 2.0);
  EXPECT_FALSE(camera.project(camera.centre() - Eigen::Vector3d(0.0, 0.1, 0.0), uv));
  EXPECT_EQ(uv, Eigen::Vector2d(1.0, 2.0));
  EXPECT_FALSE(camera.project(camera.centre() + Eigen::Vector3d(0.0, 0.01, 0.0), uv));
  EXPECT_TRUE(camera.project(camera.centre() - Eigen::Vector3d(0.0, 0.1, 0.0)).hasNaN());
  EXPECT_TRUE(camera.projection_jacobian(camera.centre()).hasNaN());
  EXPECT_FALSE(camera.in_view(Eigen::Vector3d(camera.centre() - Eigen::Vector3d(0.0, 0.1, 0.0))));
}

TEST(Camera, InViewHonoursTheMargin) {
  const Camera camera = project_camera();
  EXPECT_TRUE(camera.in_view(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_FALSE(camera.in_view(Eigen::Vector2d(-0.1, 10.0)));
  EXPECT_FALSE(camera.in_view(Eigen::Vector2d(1280.0, 10.0)));
  EXPECT_FALSE(camera.in_view(Eigen::Vector2d(5.0, 10.0), 10.0));
  EXPECT_TRUE(camera.in_view(Eigen::Vector2d(10.0, 10.0), 10.0));
}

std::string camera_refusal(const std::string& yaml) {
  try {
    Camera::from_config(common::ConfigMap::load_string(yaml, "cam.yaml"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const char* kGoodCamera =
    "width: 1280\nheight: 1024\nfx: 2000\nfy: 2000\ncx: 640\ncy: 512\n"
    "position: [0, -0.5, 0.1]\nrpy_deg: [-90, 0, 0]\n";

TEST(CameraConfig, GoodFileLoads) {
  EXPECT_EQ(camera_refusal(kGoodCamera), "");
}

TEST(CameraConfig, Refusals) {
  const std::string good = kGoodCamera;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(camera_refusal(replace("fx: 2000", "fx: 0")).find("fx"), std::string::npos);
  EXPECT_NE(camera_refusal(replace("cx: 640", "cx: 1300")).find("cx"), std::string::npos);
  EXPECT_NE(camera_refusal(replace("width: 1280", "width: -5")).find("width"), std::string::npos);
  EXPECT_NE(
      camera_refusal(replace("position: [0, -0.5, 0.1]", "position: [0, -0.5]")).find("position"),
      std::string::npos);
  EXPECT_NE(camera_refusal(good + "focal: 3\n").find("focal"), std::string::npos);
  EXPECT_NE(camera_refusal(replace("fy: 2000\n", "")).find("fy"), std::string::npos);
}

TEST(CameraConfig, ConstructorRefusesABadRotation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() *= 2.0;
  EXPECT_THROW(Camera(CameraIntrinsics{1000, 1000, 320, 240, 640, 480}, pose), ModelError);
  pose.linear() = -Eigen::Matrix3d::Identity();  // a reflection
  EXPECT_THROW(Camera(CameraIntrinsics{1000, 1000, 320, 240, 640, 480}, pose), ModelError);
}

class ImageJacobian : public ::testing::Test {
 protected:
  RobotModel robot = RobotModel::from_urdf_file(test::source_path("config/robot/hand.urdf"));
  Camera camera = project_camera();
  KinematicsWorkspace ws{robot};
  LinkIndex tip = robot.link_index("tweezers_tip");
};

TEST_F(ImageJacobian, MatchesFiniteDifferencesOfProjectedForwardKinematics) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(robot.num_actuated());
    for (int i = 0; i < q.size(); ++i) {
      const auto& l = robot.joint_limits()[static_cast<std::size_t>(i)];
      // Near home, so the tip stays in front of the camera.
      q[i] = std::uniform_real_distribution<double>(0.3 * l.lower, 0.3 * l.upper)(rng);
    }
    const PassiveState p{std::uniform_real_distribution<double>(-0.3, 0.3)(rng), 0.01};
    Eigen::Matrix2Xd j(2, robot.num_actuated());
    Eigen::Vector2d uv;
    ASSERT_TRUE(image_jacobian(camera, robot, ws, q, p, tip, j, &uv));
    EXPECT_TRUE(uv.isApprox(camera.project(link_position(robot, ws, q, p, tip)), 1e-12));
    Eigen::Matrix2Xd fd(2, robot.num_actuated());
    for (int c = 0; c < q.size(); ++c) {
      Eigen::VectorXd qp = q, qm = q;
      qp[c] += 1e-6;
      qm[c] -= 1e-6;
      fd.col(c) = (camera.project(link_position(robot, ws, qp, p, tip)) -
                   camera.project(link_position(robot, ws, qm, p, tip))) /
                  2e-6;
    }
    EXPECT_LT((j - fd).norm() / j.norm(), 1e-6) << trial;
  }
}

TEST_F(ImageJacobian, PseudoInverseIsARightInverse) {
  Eigen::Matrix2Xd j(2, robot.num_actuated());
  ASSERT_TRUE(
      image_jacobian(camera, robot, ws, Eigen::VectorXd::Zero(robot.num_actuated()), {}, tip, j));
  Eigen::MatrixX2d inv(robot.num_actuated(), 2);
  ASSERT_TRUE(damped_pseudo_inverse(j, 0.0, inv));
  // Products evaluated into fixed sizes first (GCC 12 sees a false null dereference in
  // Eigen's dynamic-size product temporaries under -Wnull-dereference).
  const Eigen::Matrix2d j_inv = j * inv;
  EXPECT_TRUE(j_inv.isApprox(Eigen::Matrix2d::Identity(), 1e-9));
  // Moore-Penrose conditions.
  const Eigen::Matrix2Xd j_inv_j = j_inv * j;
  EXPECT_TRUE(j_inv_j.isApprox(j, 1e-9));
  const Eigen::MatrixX2d inv_j_inv = inv * j_inv;
  EXPECT_TRUE(inv_j_inv.isApprox(inv, 1e-9));
  // Damping shrinks the step.
  Eigen::MatrixX2d damped(robot.num_actuated(), 2);
  ASSERT_TRUE(damped_pseudo_inverse(j, 100.0, damped));
  EXPECT_LT(damped.norm(), inv.norm());
}

TEST_F(ImageJacobian, PseudoInverseRefusesSingularAndBadSizes) {
  Eigen::Matrix2Xd rank1(2, 3);
  rank1 << 1, 2, 3, 2, 4, 6;
  Eigen::MatrixX2d out(3, 2);
  EXPECT_FALSE(damped_pseudo_inverse(rank1, 0.0, out));
  EXPECT_TRUE(damped_pseudo_inverse(rank1, 0.1, out));  // damping makes it invertible
  Eigen::MatrixX2d wrong(4, 2);
  EXPECT_FALSE(damped_pseudo_inverse(rank1, 0.1, wrong));
  EXPECT_FALSE(damped_pseudo_inverse(rank1, -1.0, out));
}

TEST_F(ImageJacobian, RefusesAWrongColumnCount) {
  Eigen::Matrix2Xd j(2, robot.num_actuated() + 1);
  EXPECT_FALSE(
      image_jacobian(camera, robot, ws, Eigen::VectorXd::Zero(robot.num_actuated()), {}, tip, j));
}

}  // namespace
}  // namespace tweezers::model
