#include "model/image_jacobian.hpp"

#include <cmath>

namespace tweezers::model {

bool image_jacobian(const Camera& camera, const RobotModel& model, KinematicsWorkspace& ws,
                    const Eigen::Ref<const Eigen::VectorXd>& q, const PassiveState& passive,
                    LinkIndex link, Eigen::Ref<Eigen::Matrix2Xd> jacobian,
                    Eigen::Vector2d* uv) noexcept {
  if (jacobian.cols() != model.num_actuated()) return false;
  Eigen::Matrix3Xd& position_j = ws.scratch_jacobian();
  Eigen::Vector3d point;
  if (!position_jacobian(model, ws, q, passive, link, position_j, &point)) return false;
  Eigen::Vector2d pixel;
  if (!camera.project(point, pixel)) return false;
  jacobian.noalias() = camera.projection_jacobian(point) * position_j;
  if (uv != nullptr) *uv = pixel;
  return true;
}

bool damped_pseudo_inverse(const Eigen::Ref<const Eigen::Matrix2Xd>& jacobian, double damping,
                           Eigen::Ref<Eigen::MatrixX2d> inverse) noexcept {
  if (inverse.rows() != jacobian.cols() || !(damping >= 0.0) || !std::isfinite(damping)) {
    return false;
  }
  Eigen::Matrix2d a = jacobian * jacobian.transpose();
  a.diagonal().array() += damping * damping;
  const double det = a.determinant();
  // Relative test: J J^T scales with the square of J's entries (px per rad or per m).
  if (!std::isfinite(det) || std::abs(det) <= 1e-12 * a.squaredNorm()) return false;
  Eigen::Matrix2d a_inv;
  a_inv << a(1, 1), -a(0, 1), -a(1, 0), a(0, 0);
  a_inv /= det;
  inverse.noalias() = jacobian.transpose() * a_inv;
  return true;
}

}  // namespace tweezers::model
