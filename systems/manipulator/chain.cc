#include "rled/systems/manipulator/chain.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

namespace rled::manipulator {
namespace {

bool IsIdentity(const Eigen::Isometry3d& T) {
  return T.linear() == Eigen::Matrix3d::Identity() && T.translation() == Eigen::Vector3d::Zero();
}

AxisKind KindOf(const Eigen::Vector3d& axis) {
  if (axis == Eigen::Vector3d::UnitX()) return AxisKind::kX;
  if (axis == Eigen::Vector3d::UnitY()) return AxisKind::kY;
  if (axis == Eigen::Vector3d::UnitZ()) return AxisKind::kZ;
  if (axis == -Eigen::Vector3d::UnitX()) return AxisKind::kMinusX;
  if (axis == -Eigen::Vector3d::UnitY()) return AxisKind::kMinusY;
  if (axis == -Eigen::Vector3d::UnitZ()) return AxisKind::kMinusZ;
  return AxisKind::kGeneral;
}

[[noreturn]] void Fail(const Chain& chain, int i, const std::string& what) {
  throw std::invalid_argument("Chain: " + chain.JointLabel(i) + ": " + what);
}

std::string Format(double value) {
  std::ostringstream s;
  s.precision(17);
  s << value;
  return s.str();
}

}  // namespace

FixedRotation FixedRotation::Classify(const Matrix3<double>& R) {
  constexpr double kExact = 1e-15;
  auto about = [&](int axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    return std::abs(R(axis, axis) - 1.0) < kExact && std::abs(R(axis, a)) < kExact && std::abs(R(axis, b)) < kExact &&
           std::abs(R(a, axis)) < kExact && std::abs(R(b, axis)) < kExact;
  };
  FixedRotation out;
  if ((R - Matrix3<double>::Identity()).cwiseAbs().maxCoeff() == 0.0) return out;
  const FixedRotationKind kinds[3] = {FixedRotationKind::kAboutX, FixedRotationKind::kAboutY,
                                      FixedRotationKind::kAboutZ};
  for (int axis = 0; axis < 3; ++axis) {
    if (about(axis)) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      out.kind = kinds[axis];
      out.cos = R(a, a);
      out.sin = R(b, a);
      return out;
    }
  }
  out.kind = FixedRotationKind::kGeneral;
  return out;
}

void CheckRotation(const Eigen::Matrix3d& R, const std::string& what, double tolerance) {
  if (!R.allFinite()) {
    throw std::invalid_argument(what + ": rotation has a non-finite entry");
  }
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > tolerance || R.determinant() < 0.0) {
    std::ostringstream message;
    message << what << ": rotation is not orthonormal (max |RᵀR − I| = " << error
            << ", tolerance " << tolerance << ", det = " << R.determinant() << ")";
    throw std::invalid_argument(message.str());
  }
}

Chain::Chain(std::string name, std::vector<Segment> segments, const Eigen::Isometry3d& tool_in_last_link,
             const Eigen::Vector3d& gravity)
    : name_(std::move(name)),
      segments_(std::move(segments)),
      tool_in_last_link_(tool_in_last_link),
      gravity_(gravity) {
  const int n = num_joints();
  if (n < 1 || n > kMaxJoints) {
    throw std::invalid_argument("Chain '" + name_ + "': has " + std::to_string(n) +
                                " joints; a chain has 1 to " + std::to_string(kMaxJoints));
  }
  if (!gravity_.allFinite()) {
    throw std::invalid_argument("Chain '" + name_ + "': gravity is not finite");
  }
  CheckRotation(tool_in_last_link_.linear(), "Chain '" + name_ + "': tool frame");
  if (!tool_in_last_link_.translation().allFinite()) {
    throw std::invalid_argument("Chain '" + name_ + "': tool frame translation is not finite");
  }
  constants_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    Segment& segment = segments_[static_cast<size_t>(i)];
    Joint& joint = segment.joint;
    const LinkInertia& inertia = segment.link.inertia;
    CheckRotation(joint.placement.linear(), "Chain: " + JointLabel(i) + ": placement");
    CheckRotation(segment.link.frame_in_joint.linear(), "Chain: " + JointLabel(i) + ": link frame");
    if (!joint.placement.translation().allFinite() || !segment.link.frame_in_joint.translation().allFinite()) {
      Fail(*this, i, "a translation is not finite");
    }
    const double axis_norm = joint.axis.norm();
    if (!std::isfinite(axis_norm) || axis_norm < 1e-12) {
      Fail(*this, i, "axis has norm " + Format(axis_norm) + "; it must be a finite non-zero vector");
    }
    joint.axis /= axis_norm;
    const bool prismatic = joint.type == JointType::kPrismatic;
    const char* position_unit = prismatic ? "m" : "rad";
    if (std::isnan(joint.lower_limit) || std::isnan(joint.upper_limit) || joint.lower_limit > joint.upper_limit) {
      Fail(*this, i, "limits [" + Format(joint.lower_limit) + ", " + Format(joint.upper_limit) + "] " +
                         position_unit + " are not an interval");
    }
    if (std::isnan(joint.velocity_limit) || joint.velocity_limit <= 0.0) {
      Fail(*this, i, "velocity limit " + Format(joint.velocity_limit) + " must be > 0 (+inf when there is none)");
    }
    if (std::isnan(joint.effort_limit) || joint.effort_limit <= 0.0) {
      Fail(*this, i, "effort limit " + Format(joint.effort_limit) + " must be > 0 (+inf when there is none)");
    }
    if (!std::isfinite(joint.rotor_inertia) || joint.rotor_inertia < 0.0) {
      Fail(*this, i, "rotor inertia " + Format(joint.rotor_inertia) + (prismatic ? " kg" : " kg·m²") +
                         " must be finite and >= 0");
    }
    if (!std::isfinite(joint.viscous_friction) || joint.viscous_friction < 0.0) {
      Fail(*this, i, "viscous friction " + Format(joint.viscous_friction) + (prismatic ? " N·s/m" : " N·m·s/rad") +
                         " must be finite and >= 0");
    }
    if (!std::isfinite(inertia.mass) || inertia.mass < 0.0) {
      Fail(*this, i, "mass " + Format(inertia.mass) + " kg must be finite and >= 0");
    }
    if (!inertia.center_of_mass.allFinite() || !inertia.inertia_about_com.allFinite()) {
      Fail(*this, i, "centre of mass or inertia is not finite");
    }
    const Eigen::Matrix3d& I = inertia.inertia_about_com;
    const double scale = std::max(1.0, I.cwiseAbs().maxCoeff());
    if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
      Fail(*this, i, "inertia about the centre of mass is not symmetric");
    }
    const double min_eigenvalue = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff();
    if (min_eigenvalue < -1e-12 * scale) {
      Fail(*this, i, "inertia about the centre of mass has eigenvalue " + Format(min_eigenvalue) +
                         " kg·m²; it must be positive semi-definite");
    }

    JointConstants& c = constants_[static_cast<size_t>(i)];
    c.prismatic = prismatic;
    has_prismatic_joint_ = has_prismatic_joint_ || prismatic;
    c.placement = Placement<double>::FromIsometry(joint.placement);
    c.placement_is_identity = IsIdentity(joint.placement);
    c.placement_rotation = FixedRotation::Classify(c.placement.R);
    c.axis = joint.axis;
    c.axis_kind = KindOf(joint.axis);
    c.link_in_joint = Placement<double>::FromIsometry(segment.link.frame_in_joint);
    c.link_is_identity = IsIdentity(segment.link.frame_in_joint);
    c.link_rotation = FixedRotation::Classify(c.link_in_joint.R);
    c.from_previous_joint = i == 0 ? c.placement : constants_[static_cast<size_t>(i - 1)].link_in_joint * c.placement;
    c.mass = inertia.mass;
    c.com_in_joint = c.link_in_joint.R * inertia.center_of_mass + c.link_in_joint.p;
    c.inertia_about_com_in_joint = c.link_in_joint.R * I * c.link_in_joint.R.transpose();
    c.inertia_about_com_in_joint = 0.5 * (c.inertia_about_com_in_joint + c.inertia_about_com_in_joint.transpose()).eval();
    c.rotor_inertia = joint.rotor_inertia;
    c.viscous_friction = joint.viscous_friction;
  }
  tool_in_last_joint_ = constants_.back().link_in_joint * Placement<double>::FromIsometry(tool_in_last_link_);
}

const char* ToString(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kPrismatic:
      return "prismatic";
  }
  return "unknown joint type";
}

JointVectord Chain::lower_limits() const {
  JointVectord v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joint(i).lower_limit;
  return v;
}
JointVectord Chain::upper_limits() const {
  JointVectord v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joint(i).upper_limit;
  return v;
}
JointVectord Chain::rotor_inertias() const {
  JointVectord v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joint(i).rotor_inertia;
  return v;
}
JointVectord Chain::viscous_frictions() const {
  JointVectord v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joint(i).viscous_friction;
  return v;
}

Chain Chain::WithTool(const Eigen::Isometry3d& tool_in_last_link) const {
  return Chain(name_, segments_, tool_in_last_link, gravity_);
}
Chain Chain::WithGravity(const Eigen::Vector3d& gravity) const {
  return Chain(name_, segments_, tool_in_last_link_, gravity);
}
Chain Chain::WithRotorInertias(const JointVectord& rotor_inertias) const {
  if (rotor_inertias.size() != num_joints()) {
    throw std::invalid_argument("Chain '" + name_ + "': WithRotorInertias: " + std::to_string(rotor_inertias.size()) +
                                " rotor inertias for " + std::to_string(num_joints()) + " joints");
  }
  std::vector<Segment> segments = segments_;
  for (int i = 0; i < num_joints(); ++i) segments[static_cast<size_t>(i)].joint.rotor_inertia = rotor_inertias[i];
  // The constructor checks each value (finite, >= 0) and names the joint.
  return Chain(name_, std::move(segments), tool_in_last_link_, gravity_);
}

std::string Chain::JointLabel(int i) const {
  std::string label = "joint " + std::to_string(i + 1);
  if (i >= 0 && i < num_joints() && !segments_[static_cast<size_t>(i)].joint.name.empty()) {
    label += " '" + segments_[static_cast<size_t>(i)].joint.name + "'";
  }
  return label + " of chain '" + name_ + "'";
}

}  // namespace rled::manipulator
