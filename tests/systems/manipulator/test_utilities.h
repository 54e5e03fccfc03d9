#pragma once
/// Shared helpers of the manipulator tests: random states, finite differences, and a
/// general (non-DH) random chain that exercises every code path of the algorithms.

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "rled/systems/manipulator/chain.h"
#include "rled/systems/manipulator/types.h"

namespace rled::manipulator::testing {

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
inline Chain RandomGeneralChain(std::mt19937& rng, int n) {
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
  return Chain("random general chain", std::move(segments), tool, Eigen::Vector3d(0.3, -0.2, -9.81));
}

}  // namespace rled::manipulator::testing
