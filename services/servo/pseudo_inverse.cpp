#include "services/servo/pseudo_inverse.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace tweezers::servo {

PinvReport weighted_damped_pinv(const TaskMat& j, const JointVec& w, const PinvParams& p,
                                PinvWorkspace& ws) noexcept {
  const Eigen::Index m = j.rows();
  const Eigen::Index n = j.cols();
  ws.a.resize(m, n);
  for (Eigen::Index c = 0; c < n; ++c) ws.a.col(c) = j.col(c) * w(c);

  // Singular values of A are the square roots of the eigenvalues of A A^T (at most 2x2,
  // closed form: cheaper and allocation-free compared with a general SVD).
  Eigen::Matrix2d g = Eigen::Matrix2d::Zero();
  g.topLeftCorner(m, m) = ws.a * ws.a.transpose();
  double sigma_min = 0.0;
  if (m == 1) {
    sigma_min = std::sqrt(std::max(0.0, g(0, 0)));
  } else {
    const double tr = g(0, 0) + g(1, 1);
    const double det = g(0, 0) * g(1, 1) - g(0, 1) * g(1, 0);
    const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    sigma_min = std::sqrt(std::max(0.0, 0.5 * tr - disc));
  }

  PinvReport r;
  r.min_singular_value = sigma_min;
  double lambda2 = 0.0;
  if (sigma_min < p.epsilon) {
    r.singular = true;
    const double ratio = sigma_min / p.epsilon;
    lambda2 = p.lambda_max * p.lambda_max * (1.0 - ratio * ratio);
  }
  r.damping = std::sqrt(lambda2);

  Eigen::Matrix2d inv = Eigen::Matrix2d::Zero();
  if (m == 1) {
    const double d = g(0, 0) + lambda2;
    inv(0, 0) = d > 0.0 ? 1.0 / d : 0.0;
  } else {
    Eigen::Matrix2d gd = g + lambda2 * Eigen::Matrix2d::Identity();
    const double det = gd.determinant();
    // A rank-deficient, undamped A (lambda_max = 0 and sigma = 0) has no inverse: the
    // task gets no motion rather than infinities.
    if (std::abs(det) > 1e-300) inv = gd.inverse();
  }
  ws.a_pinv.resize(n, m);
  ws.a_pinv = ws.a.transpose() * inv.topLeftCorner(m, m);
  return r;
}

void resolve(const PinvWorkspace& ws, const JointVec& w, const TaskVec& xidot,
             const JointVec& qdot_null, JointVec& qdot) noexcept {
  const Eigen::Index n = w.size();
  JointVec s_task = ws.a_pinv * xidot;
  JointVec s_null(n);
  for (Eigen::Index i = 0; i < n; ++i) s_null(i) = w(i) > 0.0 ? qdot_null(i) / w(i) : 0.0;
  // (I - A^+ A) s_null, computed as s_null - A^+ (A s_null) to stay O(n m).
  const TaskVec as = ws.a * s_null;
  s_null -= ws.a_pinv * as;
  qdot.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) qdot(i) = w(i) * (s_task(i) + s_null(i));
}

}  // namespace tweezers::servo
