#pragma once
/// Forward kinematics of every frame of the chain (docs/model.md §1).

#include <cmath>
#include <type_traits>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/input_checks.h"
#include "rled/systems/manipulator/joint_rotation.h"
#include "rled/systems/manipulator/sin_cos.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator {
namespace internal {

/// The general path of ForwardKinematicsUnchecked: per joint, the joint frame before its
/// motion (the previous link frame ∘ the placement), then the motion. kMixed: the chain
/// has prismatic joints (Workspace::has_prismatic); without it the joint.prismatic tests
/// vanish at compile time and the revolute code is all there is.
template <bool kMixed, class S>
void ForwardKinematicsGeneral(Workspace<S>& ws, const std::array<S, kMaxJoints>& sines,
                              const std::array<S, kMaxJoints>& cosines) {
  Placement<S> before_rotation;
  for (int i = 0; i < ws.n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    // The joint frame before its rotation: the previous link frame ∘ the joint placement.
    if (i == 0) {
      before_rotation = joint.placement;
    } else if (joint.placement_is_identity) {
      before_rotation = ws.link_frames[k - 1];
    } else {
      ComposeFixed(ws.link_frames[k - 1], joint.placement_rotation, joint.placement.p, before_rotation);
    }
    Placement<S>& frame = ws.joint_frames[k];
    if (kMixed && joint.prismatic) {
      // A translation q_i along z_i = R_before · axis: o_i = o_before + z_i q_i.
      ws.axis[k] = AxisIn(before_rotation.R, joint.axis_kind, joint.axis);
      frame.R = before_rotation.R;
      frame.p = before_rotation.p + ws.axis[k] * ws.q[i];
    } else {
      RightMultiplyByJointRotation(before_rotation.R, joint.axis_kind, joint.axis, cosines[k], sines[k], frame.R);
      frame.p = before_rotation.p;
      // The axis is invariant under its own rotation, so z_i = R_before · axis.
      ws.axis[k] = AxisIn(before_rotation.R, joint.axis_kind, joint.axis);
    }
    if (joint.link_is_identity) {
      ws.link_frames[k] = frame;
    } else {
      ComposeFixed(frame, joint.link_rotation, joint.link_in_joint.p, ws.link_frames[k]);
    }
  }
  ws.tool_frame = ws.joint_frames[static_cast<size_t>(ws.n - 1)] * ws.tool_in_last_joint;
}

/// FK without argument checks; ws.q must hold q.
template <class S>
void ForwardKinematicsUnchecked(Workspace<S>& ws) {
  // The trig first, in its own loop: it does not depend on the chain of products below,
  // so the processor overlaps it instead of waiting on each frame.
  std::array<S, kMaxJoints> sines, cosines;
  SinCosArray(ws.q.data(), ws.n, sines.data(), cosines.data());
  if (ws.z_axis_form) {
    // The closed-form DH product of ToolFrameUnchecked, storing every frame.
    const JointConstantsOf<S>& first = ws.joint[0];
    Vector3<S> x = first.placement.R.col(0), y = first.placement.R.col(1), z = first.placement.R.col(2);
    Vector3<S> p = first.placement.p;
    for (int i = 0; i < ws.n; ++i) {
      const size_t k = static_cast<size_t>(i);
      const JointConstantsOf<S>& joint = ws.joint[k];
      const S& c = cosines[k];
      const S& s = sines[k];
      Placement<S>& frame = ws.joint_frames[k];
      frame.R.col(0) = c * x + s * y;
      frame.R.col(1) = c * y - s * x;
      frame.R.col(2) = z;
      frame.p = p;
      ws.axis[k] = z;
      const Vector3<S>& l = joint.link_in_joint.p;
      p += l.x() * frame.R.col(0) + l.y() * frame.R.col(1) + l.z() * z;
      const S& ca = joint.link_rotation.cos;
      const S& sa = joint.link_rotation.sin;
      Placement<S>& link = ws.link_frames[k];
      link.R.col(0) = frame.R.col(0);
      link.R.col(1) = ca * frame.R.col(1) + sa * z;
      link.R.col(2) = ca * z - sa * frame.R.col(1);
      link.p = p;
      x = link.R.col(0);
      y = link.R.col(1);
      z = link.R.col(2);
    }
    ws.tool_frame = ws.joint_frames[static_cast<size_t>(ws.n - 1)] * ws.tool_in_last_joint;
    return;
  }
  if (ws.has_prismatic) {
    ForwardKinematicsGeneral<true>(ws, sines, cosines);
  } else {
    ForwardKinematicsGeneral<false>(ws, sines, cosines);
  }
}

/// The general path of ToolFrameUnchecked: the last joint frame into `joint_frame`
/// (kMixed as for ForwardKinematicsGeneral), one frame moved along the chain in place with
/// ForwardKinematicsGeneral's arithmetic: the same tool frame, without storing the others.
template <bool kMixed, class S>
void ToolJointFrameGeneral(const Workspace<S>& ws, const std::array<S, kMaxJoints>& sines,
                           const std::array<S, kMaxJoints>& cosines, Placement<S>& joint_frame) {
  joint_frame = ws.joint[0].placement;
  for (int i = 0; i < ws.n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const JointConstantsOf<S>& joint = ws.joint[k];
    if (i > 0) {
      const JointConstantsOf<S>& previous = ws.joint[k - 1];
      if (!previous.link_is_identity) {
        ComposeFixedInPlace(joint_frame, previous.link_rotation, previous.link_in_joint.p);
      }
      if (!joint.placement_is_identity) ComposeFixedInPlace(joint_frame, joint.placement_rotation, joint.placement.p);
    }
    if (kMixed && joint.prismatic) {
      joint_frame.p += AxisIn(joint_frame.R, joint.axis_kind, joint.axis) * ws.q[i];
    } else {
      RightMultiplyByJointRotationInPlace(joint_frame.R, joint.axis_kind, joint.axis, cosines[k], sines[k]);
    }
  }
}

/// The tool frame only, into ws.tool_frame; ws.q must hold q. Nothing else is stored.
template <class S>
void ToolFrameUnchecked(Workspace<S>& ws) {
  const int n = ws.n;
  std::array<S, kMaxJoints> sines, cosines;
  SinCosArray(ws.q.data(), n, sines.data(), cosines.data());
  Placement<S> joint_frame;  // joint frame i, rotated by q_i
  if (ws.z_axis_joint_form) {
    // Per joint, with the previous joint frame's columns x, y, z and origin p (before its
    // rotation), and (l, Rx(α)) = the next joint's from_previous_joint:
    //   rotated frame  x' = c x + s y,  u = c y − s x,  z unchanged       (Rz(q))
    //   next frame     p += l_x x' + l_y u + l_z z,  y' = cα u + sα z,  z' = cα z − sα u  (Rx(α))
    // which is the product T = Rz(q) Tz(d) Tx(a) Rx(α) of a DH row in closed form.
    const JointConstantsOf<S>& first = ws.joint[0];
    Vector3<S> x = first.placement.R.col(0), y = first.placement.R.col(1), z = first.placement.R.col(2);
    Vector3<S> p = first.placement.p;
    for (int i = 0; i + 1 < n; ++i) {
      const size_t k = static_cast<size_t>(i);
      const JointConstantsOf<S>& next = ws.joint[k + 1];
      const S& c = cosines[k];
      const S& s = sines[k];
      const Vector3<S> x1 = c * x + s * y;
      const Vector3<S> u = c * y - s * x;
      const Vector3<S>& l = next.from_previous_joint.p;
      p += l.x() * x1 + l.y() * u + l.z() * z;
      const S& ca = next.from_previous_rotation.cos;
      const S& sa = next.from_previous_rotation.sin;
      y = ca * u + sa * z;
      z = ca * z - sa * u;
      x = x1;
    }
    const size_t last = static_cast<size_t>(n - 1);
    joint_frame.R.col(0) = cosines[last] * x + sines[last] * y;
    joint_frame.R.col(1) = cosines[last] * y - sines[last] * x;
    joint_frame.R.col(2) = z;
    joint_frame.p = p;
  } else if (ws.has_prismatic) {
    ToolJointFrameGeneral<true>(ws, sines, cosines, joint_frame);
  } else {
    ToolJointFrameGeneral<false>(ws, sines, cosines, joint_frame);
  }
  ComposeFixed(joint_frame, ws.tool_rotation, ws.tool_in_last_joint.p, ws.tool_frame);
}

template <class S, class Derived>
void LoadJointVector(const Chain& chain, const Eigen::MatrixBase<Derived>& x, JointVector<S>& out,
                     const char* argument, const char* algorithm) {
  static_assert(std::is_same_v<typename Derived::Scalar, S>,
                "the joint vector's scalar type must be the workspace's scalar type");
  CheckJointVector(chain, x, argument, algorithm);
  out = x;
}

}  // namespace internal

/// The kinematics stage (docs/manipulator.md, "Stages"; Pinocchio's `forwardKinematics`):
/// fills ws.q, ws.joint_frames, ws.link_frames (DH frame i for a DH-built chain),
/// ws.tool_frame and ws.axis (z_i in the base frame) at q, every call. The stages that
/// take its result (ComputeArticulatedInertias) say "after ForwardKinematics at q" and
/// read these members as they are. Throws std::invalid_argument on a wrong size, a
/// non-finite q or a workspace made for another chain.
template <class S, class Derived>
void ForwardKinematics(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Derived>& q) {
  internal::CheckWorkspace(chain, ws, "ForwardKinematics");
  internal::LoadJointVector(chain, q, ws.q, "q", "ForwardKinematics");
  internal::ForwardKinematicsUnchecked(ws);
}

/// The tool frame only (base frame) at q, into ws.q and ws.tool_frame; returns it. Stores
/// no other frame (ws.joint_frames, ws.link_frames and ws.axis are left as they were, so
/// they no longer belong to ws.q): the call to
/// use when only the tool pose is wanted, e.g. against KDL's ChainFkSolverPos::JntToCart.
/// A chain whose joint frames follow each other as in a DH table (Workspace::z_axis_joint_form:
/// standard or modified DH, or a URDF written from either) runs the closed-form DH product.
/// Same checks as ForwardKinematics.
template <class S, class Derived>
const Placement<S>& ToolFrame(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Derived>& q) {
  internal::CheckWorkspace(chain, ws, "ToolFrame");
  internal::LoadJointVector(chain, q, ws.q, "q", "ToolFrame");
  internal::ToolFrameUnchecked(ws);
  return ws.tool_frame;
}

/// The tool pose in the base frame at q (runs ForwardKinematics, so every frame is filled).
template <class S, class Derived>
Eigen::Transform<S, 3, Eigen::Isometry> ToolPose(const Chain& chain, Workspace<S>& ws,
                                                 const Eigen::MatrixBase<Derived>& q) {
  ForwardKinematics(chain, ws, q);
  return ws.tool_frame.ToIsometry();
}

}  // namespace rled::manipulator
