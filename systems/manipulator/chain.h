#pragma once
/// The immutable model of a serial chain of revolute and prismatic joints (STYLE.md: the Pinocchio
/// model/workspace split; the workspace is rled::manipulator::Workspace).

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rled/systems/manipulator/link_inertia.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator {

/// What a joint's coordinate q does: rotate about the axis (rad) or slide along it (m).
/// A URDF "continuous" joint is revolute without limits; a fixed joint is no joint (the
/// loaders merge it into the next link).
enum class JointType { kRevolute, kPrismatic };

const char* ToString(JointType type);

/// A joint in the general form that URDF and KDL use: a fixed placement of the joint
/// frame in the previous link's frame, and an axis through the joint frame's origin. The
/// joint coordinate q rotates (revolute) or translates (prismatic) everything after it
/// about or along that axis.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// The joint frame in the previous link frame (the base frame for the first joint).
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  /// The axis in the joint frame; normalised by Chain, must not be zero.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower_limit = -std::numeric_limits<double>::infinity();  ///< rad (m if prismatic)
  double upper_limit = std::numeric_limits<double>::infinity();   ///< rad (m if prismatic)
  /// |q̇| limit, rad/s (m/s); +∞ when not given. Data for planners and checks, not the dynamics.
  double velocity_limit = std::numeric_limits<double>::infinity();
  /// |τ| limit, N·m (N); +∞ when not given. Data for planners and checks, not the dynamics.
  double effort_limit = std::numeric_limits<double>::infinity();
  /// Rotor inertia reflected to the joint (kg·m²; for a prismatic joint the reflected mass,
  /// kg), added on M's diagonal: M = M_links + diag(N² J_m) for a motor of rotor inertia J_m
  /// behind a gear of ratio N (docs/model.md §2; the paper's MM, with N = 1).
  /// WithRotorInertias sets it from the motors.
  double rotor_inertia = 0.0;
  /// Viscous friction D_ii (N·m·s/rad; N·s/m if prismatic) of docs/model.md §2; optional in
  /// the dynamics algorithms.
  double viscous_friction = 0.0;
};

/// The link a joint moves: its frame relative to the rotated joint frame (KDL's f_tip;
/// the DH transform of a standard DH row, identity for URDF and modified DH) and its mass
/// properties in that link frame.
struct Link {
  std::string name;
  Eigen::Isometry3d frame_in_joint = Eigen::Isometry3d::Identity();
  LinkInertia inertia;
};

/// One joint and the link after it.
struct Segment {
  Joint joint;
  Link link;
};

/// How a joint axis is stored for the fast paths of the algorithms: a coordinate axis, its
/// opposite (Rot(−e, q) = Rot(e, −q), as the −z and −x axes of ROS-Industrial's URDFs), or
/// general.
enum class AxisKind { kX, kY, kZ, kMinusX, kMinusY, kMinusZ, kGeneral };

/// A fixed rotation stored for fast products: the identity, a rotation about a
/// coordinate axis (then only its cosine and sine are used: R · F mixes two columns, as
/// for the Rx(α) of a DH row), or general.
enum class FixedRotationKind { kIdentity, kAboutX, kAboutY, kAboutZ, kGeneral };
struct FixedRotation {
  FixedRotationKind kind = FixedRotationKind::kIdentity;
  double cos = 1.0;
  double sin = 0.0;
  static FixedRotation Classify(const Matrix3<double>& R);
};

/// The constants of one joint that the algorithms use, derived once by Chain:
/// everything expressed in the joint frame, the frame that rotates with the joint angle.
struct JointConstants {
  /// The joint slides along its axis (JointType::kPrismatic): its motion subspace is
  /// [v; ω] = [axis; 0] instead of [0; axis], in the joint frame.
  bool prismatic = false;
  Placement<double> placement;           ///< joint frame in the previous link frame
  bool placement_is_identity = false;
  Vector3<double> axis;                  ///< unit axis in the joint frame
  AxisKind axis_kind = AxisKind::kGeneral;
  FixedRotation placement_rotation;      ///< placement.R, classified
  Placement<double> link_in_joint;       ///< link frame in the rotated joint frame
  bool link_is_identity = false;
  FixedRotation link_rotation;           ///< link_in_joint.R, classified
  /// The joint frame (at q_i = 0) in the previous *joint* frame (rotated by q_{i−1}):
  /// previous link_in_joint ∘ placement. The dynamics recursions run on joint frames.
  Placement<double> from_previous_joint;
  double mass = 0.0;                     ///< kg
  Vector3<double> com_in_joint;          ///< m
  Matrix3<double> inertia_about_com_in_joint;  ///< kg·m²
  double rotor_inertia = 0.0;            ///< kg·m² (kg if prismatic)
  double viscous_friction = 0.0;         ///< N·m·s/rad (N·s/m if prismatic)
};

/// A serial chain of 1 to kMaxJoints joints, a tool frame and gravity.
/// Immutable after construction; every algorithm takes it with a Workspace made from it.
///
/// Frames: the base frame 0; for joint i (1-based in messages and docs, 0-based in the
/// API) its joint frame, and link frame i (the DH frame i of a DH-built chain); the tool
/// frame, fixed in the last link frame.
class Chain {
 public:
  /// Throws std::invalid_argument naming the joint (index and name) and the value at
  /// fault: no segments or more than kMaxJoints, a zero or non-finite axis, a placement
  /// whose rotation is not orthonormal, negative mass, rotor inertia or friction, an
  /// inertia that is not symmetric positive semi-definite, lower limit above upper limit.
  Chain(std::string name, std::vector<Segment> segments,
        const Eigen::Isometry3d& tool_in_last_link = Eigen::Isometry3d::Identity(),
        const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

  const std::string& name() const { return name_; }
  int num_joints() const { return static_cast<int>(segments_.size()); }
  const std::vector<Segment>& segments() const { return segments_; }
  /// Whether any joint is prismatic. Decided once here: the algorithms take their
  /// all-revolute code when it is false (the same operations as for a chain that could
  /// hold revolute joints only) and otherwise the code that handles both types.
  bool has_prismatic_joint() const { return has_prismatic_joint_; }
  const Joint& joint(int i) const { return segments_.at(static_cast<size_t>(i)).joint; }
  const Link& link(int i) const { return segments_.at(static_cast<size_t>(i)).link; }
  /// The tool frame in the last link frame.
  const Eigen::Isometry3d& tool_in_last_link() const { return tool_in_last_link_; }
  /// Gravity in the base frame (m/s²), 9.81 along −z0 by default (docs/model.md §2).
  const Eigen::Vector3d& gravity() const { return gravity_; }

  JointVectord lower_limits() const;
  JointVectord upper_limits() const;
  JointVectord rotor_inertias() const;
  JointVectord viscous_frictions() const;

  /// A copy with another tool frame, or another gravity.
  Chain WithTool(const Eigen::Isometry3d& tool_in_last_link) const;
  Chain WithGravity(const Eigen::Vector3d& gravity) const;
  /// A copy whose joints have these rotor inertias (kg·m², one per joint, each finite and
  /// ≥ 0), in place of their own: e.g. the motors' N² J_m
  /// (actuators::ReflectedRotorInertias). Throws std::invalid_argument naming the chain
  /// (wrong size) or the joint (bad value).
  Chain WithRotorInertias(const JointVectord& rotor_inertias) const;

  /// "joint 3 'elbow' of chain 'paper arm'" for messages; i is 0-based.
  std::string JointLabel(int i) const;

  /// The derived constants of joint i (0-based), for the algorithms.
  const JointConstants& constants(int i) const { return constants_[static_cast<size_t>(i)]; }
  /// The tool frame in the last joint frame (last link_in_joint ∘ tool).
  const Placement<double>& tool_in_last_joint() const { return tool_in_last_joint_; }

 private:
  std::string name_;
  std::vector<Segment> segments_;
  Eigen::Isometry3d tool_in_last_link_;
  Eigen::Vector3d gravity_;
  std::vector<JointConstants> constants_;
  Placement<double> tool_in_last_joint_;
  bool has_prismatic_joint_ = false;
};

/// Throws std::invalid_argument naming `what` if R is not a rotation: ‖RᵀR − I‖_max above
/// `tolerance`, det(R) < 0, or a non-finite entry.
void CheckRotation(const Eigen::Matrix3d& R, const std::string& what, double tolerance = 1e-9);

}  // namespace rled::manipulator
