#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// Element-wise limits, y_i = min(max(u_i, lower_i), upper_i) (a voltage or torque
/// limit). A limit may be ±infinity (no limit on that side); a NaN input passes through
/// as NaN so that the simulator reports it instead of a limit hiding it.
///
///              ┌──────────────┐
///   u   ───▶   │  Saturation  │ ───▶ y     (direct feedthrough)
///              └──────────────┘
class Saturation final : public LeafSystem {
 public:
  /// `lower` and `upper` of equal size >= 1, no NaN, and lower_i <= upper_i; otherwise
  /// std::invalid_argument naming the block, the element and both values.
  Saturation(std::string name, Eigen::VectorXd lower, Eigen::VectorXd upper);
  /// The same scalar limits on each of `size` elements.
  Saturation(std::string name, double lower, double upper, int size = 1);

  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  void Declare();

  const InputPort* u_ = nullptr;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace rled
