#pragma once
/// Forward dynamics (MODEL.md §2): q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) [− D q̇]), with M from
/// CRBA, the bias from RNEA at q̈ = 0, and a Cholesky solve (M is symmetric positive definite).

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rled/systems/manipulator/crba.h"
#include "rled/systems/manipulator/rnea.h"

namespace rled::manipulator {
namespace internal {

/// In-place Cholesky M = L Lᵀ into the lower triangle of `L`, then solves L Lᵀ x = b in
/// place of b. A plain loop: no heap, any scalar type. Throws std::runtime_error if a
/// pivot is not positive (M not positive definite).
template <class S>
void CholeskySolveInPlace(const Chain& chain, const JointMatrix<S>& M, JointMatrix<S>& L, JointVector<S>& b) {
  using std::sqrt;
  const int n = static_cast<int>(M.rows());
  L = M;
  for (int j = 0; j < n; ++j) {
    S pivot = L(j, j);
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(ValueOf(pivot) > 0.0)) {
      std::ostringstream message;
      message << "ForwardDynamics: the mass matrix is not positive definite (pivot " << ValueOf(pivot) << " at "
              << chain.JointLabel(j) << ")";
      throw std::runtime_error(message.str());
    }
    const S diagonal = sqrt(pivot);
    L(j, j) = diagonal;
    for (int i = j + 1; i < n; ++i) {
      S value = L(i, j);
      for (int k = 0; k < j; ++k) value -= L(i, k) * L(j, k);
      L(i, j) = value / diagonal;
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    S value = b[i];
    for (int k = 0; k < i; ++k) value -= L(i, k) * b[k];
    b[i] = value / L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ x = y
    S value = b[i];
    for (int k = i + 1; k < n; ++k) value -= L(k, i) * b[k];
    b[i] = value / L(i, i);
  }
}

}  // namespace internal

/// q̈ from τ at (q, q̇). Fills ws.mass_matrix, ws.cholesky_factor (lower triangle) and
/// ws.joint_acceleration, and returns q̈.
template <class S, class Dq, class Dv, class Dt>
const JointVector<S>& ForwardDynamics(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Dq>& q,
                                      const Eigen::MatrixBase<Dv>& v, const Eigen::MatrixBase<Dt>& tau,
                                      Friction friction = Friction::kExcluded) {
  internal::CheckWorkspace(chain, ws, "ForwardDynamics");
  internal::LoadJointVector(chain, q, ws.q, "q", "ForwardDynamics");
  internal::LoadJointVector(chain, v, ws.v, "v", "ForwardDynamics");
  internal::CheckJointVector(chain, tau, "tau", "ForwardDynamics");
  internal::RelativePlacements(ws);
  internal::RneaUnchecked(ws, true, false, true, friction);  // C q̇ + g [+ D q̇]
  internal::CrbaUnchecked(ws);
  ws.joint_acceleration = tau - ws.tau;
  internal::CholeskySolveInPlace(chain, ws.mass_matrix, ws.cholesky_factor, ws.joint_acceleration);
  return ws.joint_acceleration;
}

}  // namespace rled::manipulator
