#pragma once
/// Forward kinematics of every frame of the chain (MODEL.md §1).

#include <cmath>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/input_checks.h"
#include "rled/systems/manipulator/joint_rotation.h"
#include "rled/systems/manipulator/sin_cos.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::manipulator {
namespace internal {

/// FK without argument checks; ws.q must hold q.
template <class S>
void ForwardKinematicsUnchecked(Workspace<S>& ws) {
  // The trig first, in its own loop: it does not depend on the chain of products below,
  // so the processor overlaps it instead of waiting on each frame.
  std::array<S, kMaxJoints> sines, cosines;
  for (int i = 0; i < ws.n; ++i) SinCos(ws.q[i], sines[static_cast<size_t>(i)], cosines[static_cast<size_t>(i)]);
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
    RightMultiplyByJointRotation(before_rotation.R, joint.axis_kind, joint.axis, cosines[k], sines[k], frame.R);
    frame.p = before_rotation.p;
    // The axis is invariant under its own rotation, so z_i = R_before · axis.
    if (joint.axis_kind == AxisKind::kZ) {
      ws.axis[k] = before_rotation.R.col(2);
    } else if (joint.axis_kind == AxisKind::kX) {
      ws.axis[k] = before_rotation.R.col(0);
    } else if (joint.axis_kind == AxisKind::kY) {
      ws.axis[k] = before_rotation.R.col(1);
    } else {
      ws.axis[k].noalias() = before_rotation.R * joint.axis;
    }
    if (joint.link_is_identity) {
      ws.link_frames[k] = frame;
    } else {
      ComposeFixed(frame, joint.link_rotation, joint.link_in_joint.p, ws.link_frames[k]);
    }
  }
  ws.tool_frame = ws.joint_frames[static_cast<size_t>(ws.n - 1)] * ws.tool_in_last_joint;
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

/// Fills ws.joint_frames, ws.link_frames (DH frame i for a DH-built chain), ws.tool_frame
/// and ws.axis (z_i in the base frame) at q. Throws std::invalid_argument on a wrong size,
/// a non-finite q or a workspace made for another chain.
template <class S, class Derived>
void ForwardKinematics(const Chain& chain, Workspace<S>& ws, const Eigen::MatrixBase<Derived>& q) {
  internal::CheckWorkspace(chain, ws, "ForwardKinematics");
  internal::LoadJointVector(chain, q, ws.q, "q", "ForwardKinematics");
  internal::ForwardKinematicsUnchecked(ws);
}

/// The tool pose in the base frame at q (runs ForwardKinematics).
template <class S, class Derived>
Eigen::Transform<S, 3, Eigen::Isometry> ToolPose(const Chain& chain, Workspace<S>& ws,
                                                 const Eigen::MatrixBase<Derived>& q) {
  ForwardKinematics(chain, ws, q);
  return ws.tool_frame.ToIsometry();
}

}  // namespace rled::manipulator
