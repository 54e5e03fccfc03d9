#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"
#include "rled/systems/trajectories/operational_trajectory.h"

namespace rled::trajectories {

/// The desired end-effector motion x_d(t) of an OperationalTrajectory as a block
/// (MODEL.md §4), for the operational-to-joint-space conversion of MODEL.md §1.
///
///              ┌──────────────────────────────┐ ───▶ position       (3)  p_d, m
///              │                              │ ───▶ rotation       (9)  R_d, column-major
///              │ OperationalTrajectorySource  │ ───▶ twist          (6)  [ṗ_d; ω_d]
///              │                              │ ───▶ acceleration   (6)  [p̈_d; ω̇_d]
///              └──────────────────────────────┘ ───▶ jerk           (6)  [p⃛_d; ω̈_d]
///                                                    (all depend on time only)
///
/// No inputs and no state. Each output evaluates only its own quantity, so a diagram
/// with the jerk-free controller of MODEL.md §3, which leaves "jerk" unconnected, never
/// computes it; "rotation" is the only output that needs an SO(3) exponential.
class OperationalTrajectorySource final : public LeafSystem {
 public:
  /// Output port indices, in declaration order.
  static constexpr int kPositionPort = 0;
  static constexpr int kRotationPort = 1;
  static constexpr int kTwistPort = 2;
  static constexpr int kAccelerationPort = 3;
  static constexpr int kJerkPort = 4;

  OperationalTrajectorySource(std::string name, OperationalTrajectory trajectory);

  const OperationalTrajectory& trajectory() const { return trajectory_; }

  const OutputPort& get_position_output_port() const { return get_output_port(kPositionPort); }
  const OutputPort& get_rotation_output_port() const { return get_output_port(kRotationPort); }
  const OutputPort& get_twist_output_port() const { return get_output_port(kTwistPort); }
  const OutputPort& get_acceleration_output_port() const { return get_output_port(kAccelerationPort); }
  const OutputPort& get_jerk_output_port() const { return get_output_port(kJerkPort); }

 private:
  void CalcPosition(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcRotation(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcTwist(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcAcceleration(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;
  void CalcJerk(const Context& context, Eigen::Ref<Eigen::VectorXd> y) const;

  OperationalTrajectory trajectory_;
};

}  // namespace rled::trajectories
