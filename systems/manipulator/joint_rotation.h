#pragma once
/// R · Rot(axis, q) for a joint rotation, with fast paths for the coordinate axes and their
/// opposites (the DH case is always z): a rotation about z only mixes R's first two
/// columns. And 3 × 3 products written out so that they inline (Crba, Aba).

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator::internal {

/// Rᵀ x, as three dot products (inlined, unlike Eigen's transposed product here).
template <class S>
[[gnu::always_inline]] inline Vector3<S> TransposeTimes(const Matrix3<S>& R, const Vector3<S>& x) {
  return Vector3<S>(R.col(0).dot(x), R.col(1).dot(x), R.col(2).dot(x));
}

/// M x, inlined.
template <class S>
[[gnu::always_inline]] inline Vector3<S> Times(const Matrix3<S>& M, const Vector3<S>& x) {
  return M.col(0) * x.x() + M.col(1) * x.y() + M.col(2) * x.z();
}

/// M x for a symmetric M of which only the upper triangle is read (Aba's A and C).
template <class S>
[[gnu::always_inline]] inline Vector3<S> SymmetricTimes(const Matrix3<S>& M, const Vector3<S>& x) {
  return Vector3<S>(M(0, 0) * x.x() + M(0, 1) * x.y() + M(0, 2) * x.z(),
                    M(0, 1) * x.x() + M(1, 1) * x.y() + M(1, 2) * x.z(),
                    M(0, 2) * x.x() + M(1, 2) * x.y() + M(2, 2) * x.z());
}

template <class S>
[[gnu::always_inline]] inline void RightMultiplyByJointRotation(const Matrix3<S>& R, AxisKind kind, const Vector3<S>& axis, const S& c,
                                  const S& s, Matrix3<S>& out) {
  switch (kind) {
    case AxisKind::kZ:
      out.col(0) = c * R.col(0) + s * R.col(1);
      out.col(1) = c * R.col(1) - s * R.col(0);
      out.col(2) = R.col(2);
      return;
    case AxisKind::kX:
      out.col(0) = R.col(0);
      out.col(1) = c * R.col(1) + s * R.col(2);
      out.col(2) = c * R.col(2) - s * R.col(1);
      return;
    case AxisKind::kY:
      out.col(0) = c * R.col(0) - s * R.col(2);
      out.col(1) = R.col(1);
      out.col(2) = s * R.col(0) + c * R.col(2);
      return;
    case AxisKind::kMinusX:
      RightMultiplyByJointRotation(R, AxisKind::kX, axis, c, S(-s), out);
      return;
    case AxisKind::kMinusY:
      RightMultiplyByJointRotation(R, AxisKind::kY, axis, c, S(-s), out);
      return;
    case AxisKind::kMinusZ:
      RightMultiplyByJointRotation(R, AxisKind::kZ, axis, c, S(-s), out);
      return;
    case AxisKind::kGeneral: {
      // Rodrigues: Rot = c I + s [a]× + (1 − c) a aᵀ.
      Matrix3<S> rotation;
      const S one_minus_c = S(1) - c;
      rotation(0, 0) = c + one_minus_c * axis.x() * axis.x();
      rotation(1, 1) = c + one_minus_c * axis.y() * axis.y();
      rotation(2, 2) = c + one_minus_c * axis.z() * axis.z();
      rotation(0, 1) = one_minus_c * axis.x() * axis.y() - s * axis.z();
      rotation(1, 0) = one_minus_c * axis.x() * axis.y() + s * axis.z();
      rotation(0, 2) = one_minus_c * axis.x() * axis.z() + s * axis.y();
      rotation(2, 0) = one_minus_c * axis.x() * axis.z() - s * axis.y();
      rotation(1, 2) = one_minus_c * axis.y() * axis.z() - s * axis.x();
      rotation(2, 1) = one_minus_c * axis.y() * axis.z() + s * axis.x();
      out.noalias() = R * rotation;
      return;
    }
  }
}

/// R ← R · Rot(axis, q) in place: RightMultiplyByJointRotation's arithmetic without its
/// output matrix (ToolFrame moves one frame along the chain).
template <class S>
[[gnu::always_inline]] inline void RightMultiplyByJointRotationInPlace(Matrix3<S>& R, AxisKind kind,
                                                                       const Vector3<S>& axis, const S& c, const S& s) {
  switch (kind) {
    case AxisKind::kZ: {
      const Vector3<S> x = R.col(0);
      R.col(0) = c * x + s * R.col(1);
      R.col(1) = c * R.col(1) - s * x;
      return;
    }
    case AxisKind::kX: {
      const Vector3<S> y = R.col(1);
      R.col(1) = c * y + s * R.col(2);
      R.col(2) = c * R.col(2) - s * y;
      return;
    }
    case AxisKind::kY: {
      const Vector3<S> x = R.col(0);
      R.col(0) = c * x - s * R.col(2);
      R.col(2) = s * x + c * R.col(2);
      return;
    }
    case AxisKind::kMinusX:
      RightMultiplyByJointRotationInPlace(R, AxisKind::kX, axis, c, S(-s));
      return;
    case AxisKind::kMinusY:
      RightMultiplyByJointRotationInPlace(R, AxisKind::kY, axis, c, S(-s));
      return;
    case AxisKind::kMinusZ:
      RightMultiplyByJointRotationInPlace(R, AxisKind::kZ, axis, c, S(-s));
      return;
    case AxisKind::kGeneral: {
      Matrix3<S> out;
      RightMultiplyByJointRotation(R, kind, axis, c, s, out);
      R = out;
      return;
    }
  }
}

/// R · axis for a unit axis of the given kind: a column of R for a coordinate axis.
template <class S>
[[gnu::always_inline]] inline Vector3<S> AxisIn(const Matrix3<S>& R, AxisKind kind, const Vector3<S>& axis) {
  switch (kind) {
    case AxisKind::kZ: return R.col(2);
    case AxisKind::kX: return R.col(0);
    case AxisKind::kY: return R.col(1);
    case AxisKind::kMinusX: return -R.col(0);
    case AxisKind::kMinusY: return -R.col(1);
    case AxisKind::kMinusZ: return -R.col(2);
    case AxisKind::kGeneral: break;
  }
  return Times(R, axis);
}

/// out = R · F for a fixed rotation F (out must not alias R).
template <class S>
[[gnu::always_inline]] inline void RightMultiplyByFixedRotation(const Matrix3<S>& R, const FixedRotationOf<S>& F, Matrix3<S>& out) {
  switch (F.kind) {
    case FixedRotationKind::kIdentity: out = R; return;
    case FixedRotationKind::kAboutX: RightMultiplyByJointRotation(R, AxisKind::kX, Vector3<S>(F.R.col(0)), F.cos, F.sin, out); return;
    case FixedRotationKind::kAboutY: RightMultiplyByJointRotation(R, AxisKind::kY, Vector3<S>(F.R.col(0)), F.cos, F.sin, out); return;
    case FixedRotationKind::kAboutZ: RightMultiplyByJointRotation(R, AxisKind::kZ, Vector3<S>(F.R.col(0)), F.cos, F.sin, out); return;
    case FixedRotationKind::kGeneral: out.noalias() = R * F.R; return;
  }
}

/// out = parent ∘ (F, p): the placement of a frame fixed in `parent`'s frame.
template <class S>
[[gnu::always_inline]] inline void ComposeFixed(const Placement<S>& parent, const FixedRotationOf<S>& F, const Vector3<S>& p, Placement<S>& out) {
  RightMultiplyByFixedRotation(parent.R, F, out.R);
  out.p.noalias() = parent.R * p;
  out.p += parent.p;
}

/// frame ← frame ∘ (F, p) in place: ComposeFixed's arithmetic without its output placement.
template <class S>
[[gnu::always_inline]] inline void ComposeFixedInPlace(Placement<S>& frame, const FixedRotationOf<S>& F,
                                                       const Vector3<S>& p) {
  Vector3<S> moved;
  moved.noalias() = frame.R * p;
  frame.p += moved;
  const Vector3<S> axis = F.R.col(0);  // read by the general case only
  switch (F.kind) {
    case FixedRotationKind::kIdentity: return;
    case FixedRotationKind::kAboutX: RightMultiplyByJointRotationInPlace(frame.R, AxisKind::kX, axis, F.cos, F.sin); return;
    case FixedRotationKind::kAboutY: RightMultiplyByJointRotationInPlace(frame.R, AxisKind::kY, axis, F.cos, F.sin); return;
    case FixedRotationKind::kAboutZ: RightMultiplyByJointRotationInPlace(frame.R, AxisKind::kZ, axis, F.cos, F.sin); return;
    case FixedRotationKind::kGeneral: {
      Matrix3<S> out;
      out.noalias() = frame.R * F.R;
      frame.R = out;
      return;
    }
  }
}

}  // namespace rled::manipulator::internal
