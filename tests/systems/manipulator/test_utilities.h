#pragma once
/// Shared helpers of the manipulator tests: random states, finite differences, and a
/// general (non-DH) random chain that exercises every code path of the algorithms.

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator::testing {

/// The message of the std::invalid_argument `f` throws, or "no exception" (for
/// MatchesRegex on it).
inline std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

inline JointVectord RandomJointVector(std::mt19937& rng, int n, double magnitude) {
  std::uniform_real_distribution<double> uniform(-magnitude, magnitude);
  JointVectord x(n);
  for (int i = 0; i < n; ++i) x[i] = uniform(rng);
  return x;
}

inline Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
  return quaternion.normalized().toRotationMatrix();
}

/// The rotation vector θ k of R (log map), accurate away from θ = π.
inline Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

/// A chain in the general placement + axis form: random placements, axes along x, y, z
/// and oblique, links with frames offset from their joints, random inertias; with a tool.
/// With `with_prismatic`, every third joint from the first is prismatic (the first, the
/// oblique fourth, the seventh along y, ...).
inline Chain RandomGeneralChain(std::mt19937& rng, int n, bool with_prismatic = false) {
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  std::uniform_real_distribution<double> positive(0.2, 3.0);
  std::vector<Segment> segments(static_cast<size_t>(n));
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                  Eigen::Vector3d(0.3, -0.5, 0.8)};
  for (int i = 0; i < n; ++i) {
    Segment& s = segments[static_cast<size_t>(i)];
    s.joint.name = "g" + std::to_string(i + 1);
    s.joint.placement.linear() = RandomRotation(rng);
    s.joint.placement.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    s.joint.axis = axes[i % 4];
    if (with_prismatic && i % 3 == 0) s.joint.type = JointType::kPrismatic;
    s.joint.rotor_inertia = 0.1 * positive(rng);
    s.joint.viscous_friction = positive(rng);
    if (i % 2 == 1) {
      s.link.frame_in_joint.linear() = RandomRotation(rng);
      s.link.frame_in_joint.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    }
    s.link.inertia.mass = positive(rng);
    s.link.inertia.center_of_mass = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    const Eigen::Matrix3d R = RandomRotation(rng);
    const Eigen::Vector3d principal(0.01 * positive(rng), 0.01 * positive(rng), 0.01 * positive(rng));
    s.link.inertia.inertia_about_com = R * principal.asDiagonal() * R.transpose();
  }
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = RandomRotation(rng);
  tool.translation() = Eigen::Vector3d(0.05, -0.02, 0.1);
  return Chain(with_prismatic ? "random general chain with prismatic joints" : "random general chain",
               std::move(segments), tool, Eigen::Vector3d(0.3, -0.2, -9.81));
}

/// A symmetric positive definite inertia about the COM with principal moments `moments`
/// along random principal axes.
inline Eigen::Matrix3d RandomInertia(std::mt19937& rng, const Eigen::Vector3d& moments) {
  const Eigen::Matrix3d R = RandomRotation(rng);
  return R * moments.asDiagonal() * R.transpose();
}

/// A SCARA-like RRPR arm: shoulder and elbow about z0, a quill sliding along −z, a roll
/// about −z; offset COMs, full inertia tensors, rotor inertias (kg·m², and kg for the
/// quill), friction and a tool. Gravity is tilted (a wall-mounted base) so that the
/// revolute joints feel it too.
inline Chain ScaraChain() {
  std::mt19937 rng(2024);
  std::vector<Segment> segments(4);
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  const char* names[] = {"shoulder", "elbow", "quill", "roll"};
  for (int i = 0; i < 4; ++i) {
    Segment& s = segments[static_cast<size_t>(i)];
    s.joint.name = names[i];
    s.joint.rotor_inertia = i == 2 ? 0.8 : 0.05 * (i + 1);
    s.joint.viscous_friction = 0.5 + 0.25 * i;
  }
  segments[0].joint.placement.translation() << 0.0, 0.0, 0.4;
  segments[1].joint.placement.translation() << 0.35, 0.0, 0.02;
  segments[2].joint.placement.translation() << 0.3, 0.0, -0.05;
  segments[2].joint.type = JointType::kPrismatic;
  segments[2].joint.axis = down;
  segments[2].joint.lower_limit = -0.05;
  segments[2].joint.upper_limit = 0.2;
  segments[3].joint.axis = down;
  const double masses[] = {4.0, 2.5, 1.2, 0.4};
  const Eigen::Vector3d coms[] = {{0.17, 0.01, 0.02}, {0.14, -0.02, 0.0}, {0.0, 0.01, 0.12}, {0.01, 0.0, 0.03}};
  const Eigen::Vector3d moments[] = {{0.010, 0.05, 0.055}, {0.006, 0.03, 0.033}, {0.02, 0.021, 0.002}, {0.001, 0.0012, 0.0008}};
  for (int i = 0; i < 4; ++i) {
    LinkInertia& inertia = segments[static_cast<size_t>(i)].link.inertia;
    inertia.mass = masses[i];
    inertia.center_of_mass = coms[i];
    inertia.inertia_about_com = RandomInertia(rng, moments[i]);
  }
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0.0, 0.02, 0.08;
  return Chain("scara", std::move(segments), tool, Eigen::Vector3d(-3.0, 1.5, -9.2));
}

/// A Cartesian (gantry) arm: prismatic x, y, z on rotated placements, then a spherical
/// wrist of three revolute joints (z, y, z), with offset link frames and a tool.
inline Chain CartesianChain() {
  std::mt19937 rng(2025);
  std::vector<Segment> segments(6);
  const char* names[] = {"x", "y", "z", "wrist 1", "wrist 2", "wrist 3"};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d::UnitZ(),  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 6; ++i) {
    Segment& s = segments[static_cast<size_t>(i)];
    s.joint.name = names[i];
    s.joint.type = i < 3 ? JointType::kPrismatic : JointType::kRevolute;
    s.joint.axis = axes[i];
    s.joint.rotor_inertia = i < 3 ? 2.0 + i : 0.01 * i;
    s.joint.viscous_friction = i < 3 ? 20.0 : 0.3;
    if (i < 3) {
      s.joint.lower_limit = -0.5;
      s.joint.upper_limit = 0.8;
    }
    s.link.inertia.mass = i < 3 ? 10.0 - 2.5 * i : 0.6 - 0.15 * (i - 3);
    s.link.inertia.center_of_mass = Eigen::Vector3d(0.02 * i, -0.01 * i, 0.05);
    s.link.inertia.inertia_about_com =
        RandomInertia(rng, i < 3 ? Eigen::Vector3d(0.3, 0.4, 0.5) : Eigen::Vector3d(0.002, 0.003, 0.0025));
  }
  segments[1].joint.placement.translation() << 0.1, 0.2, 0.05;
  segments[2].joint.placement.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  segments[2].joint.placement.translation() << 0.0, 0.05, 0.3;
  segments[3].joint.placement.translation() << 0.0, 0.0, -0.1;
  segments[4].link.frame_in_joint.translation() << 0.0, 0.0, 0.06;
  segments[4].link.frame_in_joint.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() << 0.0, 0.0, 0.1;
  return Chain("cartesian", std::move(segments), tool);
}

/// The chains of the parameterised tests: 0 the paper's arm (built by the caller), 1 a
/// random general chain of `general_joints` joints, 2 the SCARA-like RRPR arm, 3 the
/// Cartesian PPP arm with a wrist, 4 a random general chain with prismatic joints.
inline const char* kChainNames[] = {"PaperArm", "GeneralChain", "Scara", "Cartesian", "GeneralChainWithPrismatic"};

}  // namespace rled::manipulator::testing
