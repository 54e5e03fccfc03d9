#include "rled/systems/trajectories/so3.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>  // determinant()

namespace rled::trajectories::so3 {

namespace {
// Below this angle the series of sin θ / θ and (1 − cos θ) / θ² (truncated after the
// θ² term, error ~θ⁴/120 < 1e-26) replace the quotients, which would divide 0 by 0
// at θ = 0 and underflow θ² for θ < 1e-154.
constexpr double kSmallAngle = 1e-6;
}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(),
       w.z(), 0.0, -w.x(),
       -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Vector3d Vee(const Eigen::Matrix3d& W) {
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& rotation_vector) {
  const double theta = rotation_vector.norm();
  double a;  // sin θ / θ
  double b;  // (1 − cos θ) / θ²
  if (theta < kSmallAngle) {
    const double theta2 = theta * theta;
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    a = std::sin(theta) / theta;
    // 1 − cos θ = 2 sin²(θ/2): no cancellation for small θ.
    const double half = std::sin(0.5 * theta) / theta;
    b = 2.0 * half * half;
  }
  const Eigen::Matrix3d W = Hat(rotation_vector);
  return Eigen::Matrix3d::Identity() + a * W + b * (W * W);
}

double OrthonormalityError(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
}

void CheckRotation(const Eigen::Matrix3d& R, const std::string& what, double tolerance) {
  if (!R.allFinite()) {
    std::ostringstream message;
    message << what << " is not a rotation: it has a non-finite entry\n" << R;
    throw std::invalid_argument(message.str());
  }
  const double error = OrthonormalityError(R);
  if (!(error <= tolerance)) {
    std::ostringstream message;
    message << what << " is not a rotation: ‖RᵀR − I‖ = " << error << " > " << tolerance;
    throw std::invalid_argument(message.str());
  }
  const double det = R.determinant();
  if (!(det > 0.0)) {
    std::ostringstream message;
    message << what << " is not a rotation: its determinant is " << det << " (a reflection)";
    throw std::invalid_argument(message.str());
  }
}

Eigen::Vector3d Log(const Eigen::Matrix3d& R, double tolerance) {
  CheckRotation(R, "so3::Log: R", tolerance);
  // R = cos θ I + sin θ k̂ + (1 − cos θ) k kᵀ, so tr R = 1 + 2 cos θ and the skew part
  // of R is sin θ k̂. atan2 of the two gives θ accurately over all of [0, π], where
  // acos alone loses half the digits near 0 and near π.
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const Eigen::Vector3d v = Vee(R);  // sin θ · k
  const double s = v.norm();
  const double theta = std::atan2(s, c);

  if (c > 0.0) {
    // θ < π/2: the skew part determines k well (its error ~1e-16 / sin θ).
    const double factor = theta < kSmallAngle ? 1.0 + theta * theta / 6.0 : theta / s;  // θ / sin θ
    return factor * v;
  }
  // θ ≥ π/2: sin θ → 0 near π, but the symmetric part (1 − cos θ) k kᵀ does not vanish
  // (1 − cos θ ≥ 1), so k is read from it: the column of k kᵀ with the largest diagonal
  // entry (≥ 1/3) is k_i k, and the sign of k is fixed by sin θ k (unknowable at θ = π,
  // where both signs are the same rotation).
  const Eigen::Matrix3d kkT = (0.5 * (R + R.transpose()) - c * Eigen::Matrix3d::Identity()) / (1.0 - c);
  Eigen::Index i = 0;
  kkT.diagonal().maxCoeff(&i);
  Eigen::Vector3d k = kkT.col(i) / std::sqrt(std::max(kkT(i, i), 0.0));
  k.normalize();
  if (k.dot(v) < 0.0) k = -k;
  return theta * k;
}

}  // namespace rled::trajectories::so3
