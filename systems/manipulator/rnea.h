#pragma once
/// The recursive Newton–Euler algorithm (Luh, Walker & Paul 1980; Craig's form, in joint
/// frames): inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + g(q) [+ D q̇] (docs/model.md §2), with
/// M including the rotor inertias on its diagonal. A prismatic joint takes Craig's
/// prismatic forms (his §6.5): no rotation of its own, its relative motion
/// in v̇ (a_i q̈_i + 2 ω_i × a_i q̇_i), and τ_i = a_iᵀ f_i, a force along the axis.

#include <array>
#include <cmath>

#include "rled/systems/manipulator/forward_kinematics.h"

namespace rled::manipulator {

/// Whether the dynamics algorithms include the viscous friction D q̇ of docs/model.md §2.
enum class Friction { kExcluded, kIncluded };

namespace internal {

/// The RNEA's own kinematics, run by every RNEA-based algorithm at every call (as
/// Pinocchio's `rnea` computes its joint placements): ws.relative[i], joint frame i in
/// joint frame i−1 at ws.q (the base frame for i = 0). The trig first, two angles at a
/// time (SinCosArray), as in ForwardKinematicsUnchecked.
/// kMixed: the chain has prismatic joints (Workspace::has_prismatic); a prismatic joint i
/// moves its frame by the axis times q_i instead of turning it.
template <bool kMixed, class S>
void RelativePlacementsOf(Workspace<S>& ws) {
  std::array<S, kMaxJoints> sines, cosines;
  SinCosArray(ws.q.data(), ws.n, sines.data(), cosines.data());
  for (int i = 0; i < ws.n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    Placement<S>& relative = ws.relative[k];
    if (kMixed && joint.prismatic) {
      relative.R = joint.from_previous_joint.R;
      relative.p = joint.from_previous_joint.p +
                   AxisIn(joint.from_previous_joint.R, joint.axis_kind, joint.axis) * ws.q[i];
      continue;
    }
    RightMultiplyByJointRotation(joint.from_previous_joint.R, joint.axis_kind, joint.axis, cosines[k], sines[k],
                                 relative.R);
    relative.p = joint.from_previous_joint.p;
  }
}

template <class S>
void RelativePlacements(Workspace<S>& ws) {
  if (ws.has_prismatic) {
    RelativePlacementsOf<true>(ws);
  } else {
    RelativePlacementsOf<false>(ws);
  }
}

/// RneaUnchecked's passes; kMixed as for RelativePlacementsOf.
template <bool kMixed, class S>
void RneaPasses(Workspace<S>& ws, bool with_velocity, bool with_acceleration, bool with_gravity, Friction friction) {
  // Outward pass (Craig, eqs. 6.45–6.50, generalised to any axis a_i in joint frame i).
  Vector3<S> omega_parent = Vector3<S>::Zero();
  Vector3<S> omega_dot_parent = Vector3<S>::Zero();
  // A base accelerating upwards at −g stands for gravity on every link.
  Vector3<S> acceleration_parent = with_gravity ? Vector3<S>(-ws.gravity) : Vector3<S>::Zero();
  for (int i = 0; i < ws.n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    const Placement<S>& relative = ws.relative[k];
    const Vector3<S>& axis = joint.axis;
    Vector3<S>& omega = ws.local_omega[k];
    Vector3<S>& omega_dot = ws.local_omega_dot[k];
    Vector3<S>& acceleration = ws.local_acceleration[k];
    const Vector3<S>& c = joint.com_in_joint;
    omega_dot.noalias() = relative.R.transpose() * omega_dot_parent;
    if (kMixed && joint.prismatic) {
      // Craig's prismatic forms: ω_i and ω̇_i carried over, the slide in v̇_i.
      const Vector3<S> parent_origin_acceleration =
          with_velocity ? Vector3<S>(omega_dot_parent.cross(relative.p) +
                                     omega_parent.cross(omega_parent.cross(relative.p)) + acceleration_parent)
                        : Vector3<S>(omega_dot_parent.cross(relative.p) + acceleration_parent);
      acceleration.noalias() = relative.R.transpose() * parent_origin_acceleration;
      if (with_acceleration) acceleration += axis * ws.a[i];
      if (with_velocity) {
        omega.noalias() = relative.R.transpose() * omega_parent;
        acceleration += S(2) * omega.cross(axis) * ws.v[i];
        const Vector3<S> com_acceleration = omega_dot.cross(c) + omega.cross(omega.cross(c)) + acceleration;
        ws.force[k] = joint.mass * com_acceleration;
        const Vector3<S> I_omega = joint.inertia_about_com_in_joint * omega;
        ws.moment[k] = joint.inertia_about_com_in_joint * omega_dot + omega.cross(I_omega);
      } else {
        omega.setZero();
        ws.force[k] = joint.mass * (omega_dot.cross(c) + acceleration);
        ws.moment[k].noalias() = joint.inertia_about_com_in_joint * omega_dot;
      }
    } else if (with_velocity) {
      const Vector3<S> omega_parent_here = relative.R.transpose() * omega_parent;
      if (joint.axis_kind == AxisKind::kZ) {
        // a_i = z (every joint of a DH-built chain): ω = ω_p + z q̇ and ω̇ += (ω_p × z) q̇ =
        // (ω_p,y q̇, −ω_p,x q̇, 0) by their non-zero products only, the same values.
        omega = omega_parent_here;
        omega.z() += ws.v[i];
        omega_dot.x() += omega_parent_here.y() * ws.v[i];
        omega_dot.y() -= omega_parent_here.x() * ws.v[i];
        if (with_acceleration) omega_dot.z() += ws.a[i];
      } else {
        omega = omega_parent_here + axis * ws.v[i];
        omega_dot += omega_parent_here.cross(axis) * ws.v[i];
        if (with_acceleration) omega_dot += axis * ws.a[i];
      }
      const Vector3<S> parent_origin_acceleration = omega_dot_parent.cross(relative.p) +
                                                    omega_parent.cross(omega_parent.cross(relative.p)) +
                                                    acceleration_parent;
      acceleration.noalias() = relative.R.transpose() * parent_origin_acceleration;
      const Vector3<S> com_acceleration = omega_dot.cross(c) + omega.cross(omega.cross(c)) + acceleration;
      ws.force[k] = joint.mass * com_acceleration;
      const Vector3<S> I_omega = joint.inertia_about_com_in_joint * omega;
      ws.moment[k] = joint.inertia_about_com_in_joint * omega_dot + omega.cross(I_omega);
    } else {
      // q̇ = 0 (M q̈ and g): ω = 0 on every link, so the centripetal and gyroscopic terms
      // ω × (ω × p), ω × (ω × c), ω × I ω of Craig's eqs. 6.47–6.50 vanish exactly and are
      // not evaluated (MassMatrixTimes, GravityTorques).
      omega.setZero();
      if (with_acceleration) omega_dot += axis * ws.a[i];
      const Vector3<S> parent_origin_acceleration = omega_dot_parent.cross(relative.p) + acceleration_parent;
      acceleration.noalias() = relative.R.transpose() * parent_origin_acceleration;
      ws.force[k] = joint.mass * (omega_dot.cross(c) + acceleration);
      ws.moment[k].noalias() = joint.inertia_about_com_in_joint * omega_dot;
    }
    omega_parent = omega;
    omega_dot_parent = omega_dot;
    acceleration_parent = acceleration;
  }
  // Inward pass: f_i = F_i + R f_{i+1},  n_i = N_i + R n_{i+1} + c_i × F_i + p_{i+1} × R f_{i+1}.
  for (int i = ws.n - 1; i >= 0; --i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    const Vector3<S> inertial_force = ws.force[k];
    ws.moment[k] += joint.com_in_joint.cross(inertial_force);
    if (i + 1 < ws.n) {
      const Placement<S>& child = ws.relative[k + 1];
      const Vector3<S> child_force = child.R * ws.force[k + 1];
      ws.force[k] += child_force;
      ws.moment[k] += child.R * ws.moment[k + 1] + child.p.cross(child_force);
    }
    // τ_i = a_iᵀ n_i, or a_iᵀ f_i (a force) for a prismatic joint, as in Craig.
    S tau = kMixed && joint.prismatic           ? joint.axis.dot(ws.force[k])
            : joint.axis_kind == AxisKind::kZ ? ws.moment[k].z()  // zᵀ n_i
                                              : joint.axis.dot(ws.moment[k]);
    if (with_acceleration) tau += joint.rotor_inertia * ws.a[i];
    if (with_velocity && friction == Friction::kIncluded) tau += joint.viscous_friction * ws.v[i];
    ws.tau[i] = tau;
  }
}

/// RNEA on ws.q (and ws.v, ws.a when enabled) into ws.tau; needs RelativePlacements.
/// Each flag removes its terms exactly (zero velocity, zero acceleration, zero gravity).
template <class S>
void RneaUnchecked(Workspace<S>& ws, bool with_velocity, bool with_acceleration, bool with_gravity, Friction friction) {
  if (ws.has_prismatic) {
    RneaPasses<true>(ws, with_velocity, with_acceleration, with_gravity, friction);
  } else {
    RneaPasses<false>(ws, with_velocity, with_acceleration, with_gravity, friction);
  }
}

}  // namespace internal

/// Inverse dynamics: τ = M(q) q̈ + C(q, q̇) q̇ + g(q), plus D q̇ with Friction::kIncluded.
/// Fills ws.tau and returns it. Throws std::invalid_argument on a wrong size or a
/// non-finite entry (naming the argument and the joint).
template <class S, class Dq, class Dv, class Da>
const JointVector<S>& Rnea(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Dq>& q,
                           const Eigen::MatrixBase<Dv>& v, const Eigen::MatrixBase<Da>& a,
                           Friction friction = Friction::kExcluded) {
  internal::CheckWorkspace(chain, ws, "Rnea");
  internal::LoadJointVector(chain, q, ws.q, "q", "Rnea");
  internal::LoadJointVector(chain, v, ws.v, "v", "Rnea");
  internal::LoadJointVector(chain, a, ws.a, "a", "Rnea");
  internal::RelativePlacements(ws);
  internal::RneaUnchecked(ws, true, true, true, friction);
  return ws.tau;
}

}  // namespace rled::manipulator
