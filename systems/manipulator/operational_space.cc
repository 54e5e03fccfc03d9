#include "rled/systems/manipulator/operational_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <limits>
#include <sstream>

#include <Eigen/SVD>

#include "rled/systems/manipulator/jacobian_derivatives.h"

namespace rled::manipulator {
namespace {

/// LU with partial pivoting of a 6 × 6 matrix, P A = L U, in plain loops: for this size
/// Eigen's PartialPivLU and its inverse() go through its blocked (GEMM) kernels, which cost
/// more than the arithmetic. The loops are unrolled (their bounds are known, but GCC
/// keeps triangular loops rolled): the same operations in the same order, ~40 % fewer
/// instructions.
class Lu6 {
 public:
  explicit Lu6(const Matrix6d& A) : lu_(A) {
    #pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
      int pivot_row = k;
      #pragma GCC unroll 6
      for (int i = k + 1; i < 6; ++i) {
        if (std::abs(lu_(i, k)) > std::abs(lu_(pivot_row, k))) pivot_row = i;
      }
      row_[static_cast<size_t>(k)] = pivot_row;
      if (!(lu_(pivot_row, k) != 0.0)) {  // a zero column (or NaN): singular
        singular_ = true;
        return;
      }
      if (pivot_row != k) lu_.row(k).swap(lu_.row(pivot_row));
      const double inverse_pivot = 1.0 / lu_(k, k);
      inverse_diagonal_[k] = inverse_pivot;
      #pragma GCC unroll 6
      for (int i = k + 1; i < 6; ++i) {
        const double l = lu_(i, k) * inverse_pivot;
        lu_(i, k) = l;
        #pragma GCC unroll 6
        for (int j = k + 1; j < 6; ++j) lu_(i, j) -= l * lu_(k, j);
      }
    }
  }
  bool singular() const { return singular_; }
  /// A⁻¹ b (not singular()).
  Vector6d Solve(const Vector6d& b) const {
    Vector6d x = b;
    #pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) std::swap(x[k], x[row_[static_cast<size_t>(k)]]);
    #pragma GCC unroll 6
    for (int i = 1; i < 6; ++i) {
      #pragma GCC unroll 6
      for (int j = 0; j < i; ++j) x[i] -= lu_(i, j) * x[j];
    }
    #pragma GCC unroll 6
    for (int i = 5; i >= 0; --i) {
      #pragma GCC unroll 6
      for (int j = i + 1; j < 6; ++j) x[i] -= lu_(i, j) * x[j];
      x[i] *= inverse_diagonal_[i];
    }
    return x;
  }
  /// An upper bound on ‖A⁻¹‖₁ in O(n²) (not singular()): A⁻¹ = U⁻¹ L⁻¹ P, so ‖A⁻¹‖₁ ≤
  /// ‖U⁻¹‖₁ ‖L⁻¹‖₁, and for a triangular T, |T⁻¹| ≤ M(T)⁻¹ entrywise with M(T) the
  /// comparison matrix (|t_ii| on the diagonal, −|t_ij| off it; Higham, Accuracy and
  /// Stability of Numerical Algorithms, §8.2), whose inverse is non-negative: ‖M(T)⁻¹‖₁
  /// = max(M(T)⁻ᵀ 1), one triangular solve each. With partial pivoting (|l_ij| ≤ 1) the
  /// bound is at most 2ⁿ⁻¹ times ‖L⁻¹‖₁ too large, and in practice within a few times.
  double InverseL1NormBound() const {
    // M(U)ᵀ y = 1, forward: y_j = (1 + Σ_{i<j} |u_ij| y_i) / |u_jj|.
    std::array<double, 6> y{};
    double u_bound = 0.0;
    for (int j = 0; j < 6; ++j) {
      double sum = 1.0;
      for (int i = 0; i < j; ++i) sum += std::abs(lu_(i, j)) * y[static_cast<size_t>(i)];
      y[static_cast<size_t>(j)] = sum * std::abs(inverse_diagonal_[j]);
      u_bound = std::max(u_bound, y[static_cast<size_t>(j)]);
    }
    // M(L)ᵀ z = 1, backward: z_j = 1 + Σ_{i>j} |l_ij| z_i.
    std::array<double, 6> z{};
    double l_bound = 0.0;
    for (int j = 5; j >= 0; --j) {
      double sum = 1.0;
      for (int i = j + 1; i < 6; ++i) sum += std::abs(lu_(i, j)) * z[static_cast<size_t>(i)];
      z[static_cast<size_t>(j)] = sum;
      l_bound = std::max(l_bound, sum);
    }
    return u_bound * l_bound;
  }
  /// ‖A⁻¹‖₁, the largest column sum of |A⁻¹| (not singular()): A⁻¹ = U⁻¹ L⁻¹ P by row
  /// operations on P, six columns at a time (a row-major matrix, so each row operation
  /// is a vector operation).
  double InverseL1Norm() const {
    using RowMatrix6d = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
    RowMatrix6d X = RowMatrix6d::Identity();
    for (int k = 0; k < 6; ++k) {
      if (row_[static_cast<size_t>(k)] != k) X.row(k).swap(X.row(row_[static_cast<size_t>(k)]));
    }
    for (int i = 1; i < 6; ++i) {
      for (int j = 0; j < i; ++j) X.row(i) -= lu_(i, j) * X.row(j);
    }
    for (int i = 5; i >= 0; --i) {
      for (int j = i + 1; j < 6; ++j) X.row(i) -= lu_(i, j) * X.row(j);
      X.row(i) *= inverse_diagonal_[i];
    }
    return X.cwiseAbs().colwise().sum().maxCoeff();
  }

 private:
  Matrix6d lu_;
  Vector6d inverse_diagonal_ = Vector6d::Zero();  ///< 1 / U(i, i)
  std::array<int, 6> row_{};
  bool singular_ = false;
};

}  // namespace

double JacobianConditionNumber(const Matrix6d& J) {
  const Vector6d sigma = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
  if (sigma[5] <= 0.0) return std::numeric_limits<double>::infinity();
  return sigma[0] / sigma[5];
}

JointSpaceMotion OperationalToJointSpace(const Chain& chain, Workspace<double>& ws, const Eigen::Ref<const Vector6d>& q,
                                         const Vector6d& twist, const Vector6d& acceleration,
                                         const std::optional<Vector6d>& jerk,
                                         const OperationalToJointOptions& options) {
  const char* kName = "OperationalToJointSpace";
  if (chain.num_joints() != 6) {
    throw std::invalid_argument(std::string(kName) + ": chain '" + chain.name() + "' has " +
                                std::to_string(chain.num_joints()) + " joints; J must be square (6 joints)");
  }
  internal::CheckWorkspace(chain, ws, kName);
  internal::CheckJointVector(chain, q, "q", kName);
  internal::CheckFiniteVector(twist, 6, "twist", kName);
  internal::CheckFiniteVector(acceleration, 6, "acceleration", kName);
  if (jerk) internal::CheckFiniteVector(*jerk, 6, "jerk", kName);

  ws.q = q;
  internal::ForwardKinematicsUnchecked(ws);
  internal::JacobianUnchecked(ws);
  const Matrix6d J = ws.jacobian;
  const Lu6 lu(J);
  // The screen, in three tiers, each an upper bound on the 2-norm condition number κ₂:
  // κ₂ ≤ n κ₁ (as ‖A‖₂ ≤ √n ‖A‖₁ for n × n A), with κ₁ = ‖J‖₁ ‖J⁻¹‖₁ first from the
  // O(n²) bound on ‖J⁻¹‖₁ of the LU factors (enough away from singularities: ~100
  // instructions), then exact from J⁻¹ by row operations (cheaper than Eigen's rcond
  // estimate, which iterates); only near a singularity does the exact κ₂ (SVD) decide
  // and go into the error.
  const double J_norm = lu.singular() ? 0.0 : J.cwiseAbs().colwise().sum().maxCoeff();
  if (lu.singular() || (!(6.0 * J_norm * lu.InverseL1NormBound() <= options.max_condition_number) &&
                        !(6.0 * J_norm * lu.InverseL1Norm() <= options.max_condition_number))) {
    double condition = JacobianConditionNumber(J);
    // An exactly zero pivot cannot be solved with, whatever the SVD rounds σ_min to.
    if (lu.singular() && condition <= options.max_condition_number) {
      condition = std::numeric_limits<double>::infinity();
    }
    if (!(condition <= options.max_condition_number)) {
      std::ostringstream message;
      message << kName << ": the Jacobian of chain '" << chain.name() << "' is "
              << (std::isinf(condition) ? "singular" : "ill-conditioned") << " at q = [" << q.transpose()
              << "] (condition number " << condition << " > " << options.max_condition_number << ")";
      throw IllConditionedJacobianError(message.str(), condition);
    }
  }
  JointSpaceMotion out;
  out.velocity = lu.Solve(twist);
  ws.v = out.velocity;
  internal::VelocityRecursion(ws);
  internal::JacobianDotUnchecked(ws);
  const Matrix6d J_dot = ws.jacobian_dot;
  out.acceleration = lu.Solve(acceleration - J_dot * out.velocity);
  if (jerk) {
    ws.a = out.acceleration;
    internal::AccelerationRecursion(ws, true);
    internal::JacobianDdotUnchecked(ws);
    const Matrix6d J_ddot = ws.jacobian_ddot;
    out.jerk = lu.Solve(*jerk - 2.0 * J_dot * out.acceleration - J_ddot * out.velocity);
  }
  return out;
}

}  // namespace rled::manipulator
