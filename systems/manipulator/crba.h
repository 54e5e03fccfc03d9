#pragma once
/// The composite rigid body algorithm (Walker & Orin 1982; Featherstone, RBDA §6.2) for
/// the joint-space inertia matrix M(q) = M_links(q) + diag(MM) of MODEL.md §2.

#include "rled/systems/manipulator/rnea.h"

namespace rled::manipulator {
namespace internal {

/// [a]×[b]× = b aᵀ − (a·b) I.
template <class S>
Matrix3<S> CrossCross(const Vector3<S>& a, const Vector3<S>& b) {
  Matrix3<S> out = b * a.transpose();
  out.diagonal().array() -= a.dot(b);
  return out;
}

/// M(ws.q) into ws.mass_matrix; needs RelativePlacements.
template <class S>
void CrbaUnchecked(Workspace<S>& ws) {
  const int n = ws.n;
  // Each link's inertia about its joint frame's origin: mass, first moment m c, and
  // rotational inertia I_c − m [c]×² (parallel axes).
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    ws.composite_mass[k] = joint.mass;
    ws.composite_first_moment[k] = joint.mass * joint.com_in_joint;
    ws.composite_inertia[k] = joint.inertia_about_com_in_joint -
                              joint.mass * CrossCross<S>(joint.com_in_joint, joint.com_in_joint);
  }
  // Composite inertias, leaves to root: the subtree of i seen from joint frame i − 1,
  // with x_parent = R x + p:  h' = R h + m p,
  // I' = R I Rᵀ − m [p]×² − [p]×[R h]× − [R h]×[p]×.
  for (int i = n - 1; i >= 1; --i) {
    const size_t k = static_cast<size_t>(i);
    const Placement<S>& relative = ws.relative[k];
    const S& m = ws.composite_mass[k];
    const Vector3<S> Rh = relative.R * ws.composite_first_moment[k];
    const Matrix3<S> RI = relative.R * ws.composite_inertia[k];
    Matrix3<S> rotated;
    rotated.noalias() = RI * relative.R.transpose();
    ws.composite_mass[k - 1] += m;
    ws.composite_first_moment[k - 1] += Rh + m * relative.p;
    ws.composite_inertia[k - 1] += rotated - m * CrossCross<S>(relative.p, relative.p) -
                                   CrossCross<S>(relative.p, Rh) - CrossCross<S>(Rh, relative.p);
  }
  // Column i: the force that a unit rate of joint i needs on the composite body i
  // (f = a × h, n = I a about the origin), carried to each joint j < i and projected.
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const Vector3<S>& axis = ws.joint[k].axis;
    Vector3<S> force = axis.cross(ws.composite_first_moment[k]);
    Vector3<S> moment = ws.composite_inertia[k] * axis;
    ws.mass_matrix(i, i) = axis.dot(moment) + ws.joint[k].rotor_inertia;
    for (int j = i - 1; j >= 0; --j) {
      const Placement<S>& child = ws.relative[static_cast<size_t>(j + 1)];
      const Vector3<S> force_here = child.R * force;
      const Vector3<S> moment_here = child.R * moment + child.p.cross(force_here);
      force = force_here;
      moment = moment_here;
      const S value = ws.joint[static_cast<size_t>(j)].axis.dot(moment);
      ws.mass_matrix(j, i) = value;
      ws.mass_matrix(i, j) = value;
    }
  }
}

}  // namespace internal

/// M(q), symmetric positive definite, rotor inertias on the diagonal. Fills
/// ws.mass_matrix and returns it.
template <class S, class Dq>
const JointMatrix<S>& Crba(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Dq>& q) {
  internal::CheckWorkspace(chain, ws, "Crba");
  internal::LoadJointVector(chain, q, ws.q, "q", "Crba");
  internal::RelativePlacements(ws);
  internal::CrbaUnchecked(ws);
  return ws.mass_matrix;
}

}  // namespace rled::manipulator
