#pragma once
/// The mutable workspace of the manipulator algorithms (Pinocchio's `Data`): every buffer
/// an algorithm writes, allocated once by the constructor so that the algorithms never
/// allocate. One workspace per thread; the Chain it was made from is shared and immutable.

#include <array>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator {

/// The constants of one joint (Chain::constants) cast to the scalar type S once.
/// A FixedRotation cast to S, with its full matrix for the general case.
template <class S>
struct FixedRotationOf {
  FixedRotationKind kind = FixedRotationKind::kIdentity;
  S cos = S(1);
  S sin = S(0);
  Matrix3<S> R = Matrix3<S>::Identity();
};

template <class S>
struct JointConstantsOf {
  bool prismatic = false;  ///< Chain's JointConstants::prismatic
  Placement<S> placement;
  bool placement_is_identity = false;
  Vector3<S> axis = Vector3<S>::Zero();
  AxisKind axis_kind = AxisKind::kGeneral;
  FixedRotationOf<S> placement_rotation;
  Placement<S> link_in_joint;
  bool link_is_identity = false;
  FixedRotationOf<S> link_rotation;
  Placement<S> from_previous_joint;
  FixedRotationOf<S> from_previous_rotation;  ///< from_previous_joint.R, classified
  S mass = S(0);
  Vector3<S> com_in_joint = Vector3<S>::Zero();
  Matrix3<S> inertia_about_com_in_joint = Matrix3<S>::Zero();
  /// The inertia about the COM is diagonal in the link frame (the usual form of a DH
  /// table's link data), with these moments: LinkInertiaAboutBaseOrigin then rotates it
  /// by the link frame, 9 products instead of 27 for R I_c.
  bool inertia_diagonal_in_link = false;
  Vector3<S> principal_moments_in_link = Vector3<S>::Zero();
  /// No mass and no inertia (link 5 of the paper's arm): Aba skips its inertia and bias.
  bool massless = false;
  S rotor_inertia = S(0);
  S viscous_friction = S(0);
};

/// Which members an algorithm fills is said in each algorithm's comment. Frames are
/// placements in the base frame; joint i is 0-based here.
///
/// Nothing here remembers which q its members belong to, and no algorithm checks: the
/// members are filled by named stages (docs/manipulator.md, "Stages"), e.g. the kinematics
/// stage ForwardKinematics, and an algorithm that reads a stage's members without running
/// it says so ("after ForwardKinematics at q"). Whoever keeps a stage's result for a q
/// between calls (ArmDynamics) owns that q and the decision to reuse.
template <class S>
struct Workspace {
  using Scalar = S;

  explicit Workspace(const Chain& chain_in) : chain(&chain_in), n(chain_in.num_joints()) {
    for (int i = 0; i < n; ++i) {
      const JointConstants& c = chain_in.constants(i);
      JointConstantsOf<S>& j = joint[static_cast<size_t>(i)];
      j.prismatic = c.prismatic;
      j.placement = c.placement.cast<S>();
      j.placement_is_identity = c.placement_is_identity;
      j.axis = c.axis.cast<S>();
      j.axis_kind = c.axis_kind;
      j.link_in_joint = c.link_in_joint.cast<S>();
      j.link_is_identity = c.link_is_identity;
      j.placement_rotation = {c.placement_rotation.kind, S(c.placement_rotation.cos), S(c.placement_rotation.sin),
                              j.placement.R};
      j.link_rotation = {c.link_rotation.kind, S(c.link_rotation.cos), S(c.link_rotation.sin), j.link_in_joint.R};
      j.from_previous_joint = c.from_previous_joint.cast<S>();
      const FixedRotation from_previous = FixedRotation::Classify(c.from_previous_joint.R);
      j.from_previous_rotation = {from_previous.kind, S(from_previous.cos), S(from_previous.sin),
                                  j.from_previous_joint.R};
      j.mass = S(c.mass);
      j.com_in_joint = c.com_in_joint.cast<S>();
      j.inertia_about_com_in_joint = c.inertia_about_com_in_joint.cast<S>();
      const Eigen::Matrix3d& I_link = chain_in.link(i).inertia.inertia_about_com;
      j.inertia_diagonal_in_link = I_link.isDiagonal(0.0);  // every off-diagonal entry exactly 0
      j.principal_moments_in_link = I_link.diagonal().cast<S>();
      j.massless = c.mass == 0.0 && I_link.isZero(0.0);
      j.rotor_inertia = S(c.rotor_inertia);
      j.viscous_friction = S(c.viscous_friction);
    }
    tool_in_last_joint = chain_in.tool_in_last_joint().cast<S>();
    const FixedRotation tool_kind = FixedRotation::Classify(chain_in.tool_in_last_joint().R);
    tool_rotation = {tool_kind.kind, S(tool_kind.cos), S(tool_kind.sin), tool_in_last_joint.R};
    has_prismatic = chain_in.has_prismatic_joint();
    // The z-axis form (see z_axis_form): the first joint may have any placement.
    z_axis_form = z_axis_joint_form = !has_prismatic;
    for (int i = 0; i < n; ++i) {
      const JointConstants& c = chain_in.constants(i);
      const bool link_ok = c.link_rotation.kind == FixedRotationKind::kIdentity ||
                           c.link_rotation.kind == FixedRotationKind::kAboutX;
      z_axis_form = z_axis_form && c.axis_kind == AxisKind::kZ && link_ok && (i == 0 || c.placement_is_identity);
      const FixedRotationKind between = joint[static_cast<size_t>(i)].from_previous_rotation.kind;
      z_axis_joint_form = z_axis_joint_form && c.axis_kind == AxisKind::kZ &&
                          (i == 0 || between == FixedRotationKind::kIdentity || between == FixedRotationKind::kAboutX);
    }
    gravity = chain_in.gravity().cast<S>();
    q = v = a = tau = gravity_torques = joint_acceleration = JointVector<S>::Zero(n);
    mass_matrix = coriolis_matrix = cholesky_factor = JointMatrix<S>::Zero(n, n);
    jacobian = jacobian_dot = jacobian_ddot = Jacobian<S>::Zero(6, n);
    for (auto* array : {&omega, &omega_dot, &origin_velocity, &origin_acceleration, &axis, &axis_dot,
                        &axis_ddot, &local_omega, &local_omega_dot, &local_acceleration, &force, &moment,
                        &composite_first_moment, &motion_subspace_angular, &motion_subspace_linear,
                        &bias_moment, &bias_force,
                        &articulated_axis_moment, &articulated_axis_force, &link_first_moment}) {
      array->fill(Vector3<S>::Zero());
    }
    composite_mass.fill(S(0));
    composite_inertia.fill(Matrix3<S>::Zero());
    for (auto* array : {&articulated_angular, &articulated_coupling, &articulated_linear, &link_angular}) {
      array->fill(Matrix3<S>::Zero());
    }
    articulated_pivot_inverse.fill(S(0));
    articulated_torque.fill(S(0));
  }

  /// The chain this workspace was made for; the algorithms check that they get it.
  const Chain* chain;
  int n;
  std::array<JointConstantsOf<S>, kMaxJoints> joint;
  Placement<S> tool_in_last_joint;
  FixedRotationOf<S> tool_rotation;  ///< tool_in_last_joint.R, classified
  /// Every joint turns about its frame's z, every link frame is the rotated joint frame
  /// turned about x (or not turned) and moved, and every joint but the first has the
  /// identity placement: the form of a standard DH chain, T(i−1, i) = Rz(q) · (p, Rx(α)).
  /// ForwardKinematics then runs a closed-form product per joint. Revolute joints only.
  bool z_axis_form = false;
  /// Every joint turns about its frame's z, and every joint frame but the first is the
  /// previous (rotated) joint frame moved and turned about x (or not turned):
  /// T(i−1, i) = Rz(q_{i−1}) · (p, Rx(α)) between joint frames, wherever the chain keeps
  /// (p, Rx(α)): in the link (standard DH, z_axis_form), in the next joint's placement
  /// (modified DH, or a URDF written from a DH table as diagrams/robots/), or split between
  /// them. ToolFrame then runs the closed-form DH product on from_previous_joint. Revolute
  /// joints only.
  bool z_axis_joint_form = false;
  /// Chain::has_prismatic_joint(): each algorithm decides once per call between its
  /// all-revolute code and the code for both joint types (joint.prismatic per joint).
  bool has_prismatic = false;
  Vector3<S> gravity;

  /// The last inputs, copied by the algorithms after their checks.
  JointVector<S> q, v, a;

  // The kinematics stage, ForwardKinematics at q (and everything that calls it):
  std::array<Placement<S>, kMaxJoints> joint_frames;  ///< joint frame i (rotated by q_i)
  std::array<Placement<S>, kMaxJoints> link_frames;   ///< link frame i (DH frame i)
  Placement<S> tool_frame;                            ///< the tool frame
  std::array<Vector3<S>, kMaxJoints> axis;            ///< z_i: joint i's axis in the base frame

  // ComputeJacobian and its derivatives (base frame, reference point = tool point):
  Jacobian<S> jacobian, jacobian_dot, jacobian_ddot;
  std::array<Vector3<S>, kMaxJoints> omega;                ///< ω of link i
  std::array<Vector3<S>, kMaxJoints> omega_dot;            ///< ω̇ of link i
  std::array<Vector3<S>, kMaxJoints> origin_velocity;      ///< ȯ_i, joint frame i's origin
  std::array<Vector3<S>, kMaxJoints> origin_acceleration;  ///< ö_i
  std::array<Vector3<S>, kMaxJoints> axis_dot;             ///< ż_i
  std::array<Vector3<S>, kMaxJoints> axis_ddot;            ///< z̈_i
  Vector3<S> tool_velocity = Vector3<S>::Zero();           ///< ṗ_E
  Vector3<S> tool_acceleration = Vector3<S>::Zero();       ///< p̈_E

  // Rnea (and CrbaForwardDynamics, GravityTorques, MassMatrixTimes), in joint frames:
  std::array<Placement<S>, kMaxJoints> relative;  ///< joint frame i in joint frame i−1, at q (rnea.h)
  std::array<Vector3<S>, kMaxJoints> local_omega, local_omega_dot, local_acceleration;
  std::array<Vector3<S>, kMaxJoints> force, moment;  ///< f_i, n_i exerted on link i by link i−1
  // Crba: the composite body of links i..n−1 in the base frame, about the base origin.
  std::array<S, kMaxJoints> composite_mass;
  std::array<Vector3<S>, kMaxJoints> composite_first_moment;  ///< Σ m c (c: COM in the base frame)
  std::array<Matrix3<S>, kMaxJoints> composite_inertia;       ///< rotational inertia about the base origin
  JointVector<S> tau;                 ///< Rnea
  JointVector<S> gravity_torques;     ///< GravityTorques
  JointVector<S> joint_acceleration;  ///< ForwardDynamics
  JointMatrix<S> mass_matrix;         ///< Crba
  JointMatrix<S> coriolis_matrix;     ///< CoriolisMatrix
  JointMatrix<S> cholesky_factor;     ///< CrbaForwardDynamics: L with M = L Lᵀ

  // The articulated-inertia stage ComputeArticulatedInertias (aba.h), after ForwardKinematics
  // at q, and AbaAfterInertias after it; Aba and ForwardDynamics run all three. Spatial
  // vectors [angular; linear] in the base frame about the base origin:
  /// S_i = [z_i; o_i × z_i] for a revolute joint, [0; z_i] for a prismatic one (Crba too).
  /// The all-revolute code reads its angular part from `axis` and leaves
  /// motion_subspace_angular as it was; the code for both types fills and reads it.
  std::array<Vector3<S>, kMaxJoints> motion_subspace_angular;
  std::array<Vector3<S>, kMaxJoints> motion_subspace_linear;
  /// Articulated-body inertia I^A_i = [A B; Bᵀ C] (A, C symmetric: Aba keeps only their
  /// upper triangles up to date, the lower ones hold link i's own inertia).
  std::array<Matrix3<S>, kMaxJoints> articulated_angular, articulated_coupling, articulated_linear;
  std::array<Vector3<S>, kMaxJoints> bias_moment, bias_force;  ///< p^A_i (with I_i C_i, aba.h)
  std::array<Vector3<S>, kMaxJoints> articulated_axis_moment, articulated_axis_force;  ///< U_i = I^A_i S_i
  std::array<S, kMaxJoints> articulated_pivot_inverse;  ///< 1 / D_i, D_i = S_iᵀ U_i + rotor inertia
  std::array<S, kMaxJoints> articulated_torque;         ///< u_i = τ_i [− d_i q̇_i] − S_iᵀ p^A_i
  /// Link i's own inertia I_i = [A [h]×; [h]×ᵀ m 1]: A about the base origin, h = m c.
  std::array<Matrix3<S>, kMaxJoints> link_angular;
  std::array<Vector3<S>, kMaxJoints> link_first_moment;
};

}  // namespace rled::manipulator
