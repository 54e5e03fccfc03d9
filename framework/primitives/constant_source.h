#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// A constant vector signal, y = value.
///
///              ┌──────────────────┐
///              │  ConstantSource  │ ───▶ y     (depends on nothing: no feedthrough)
///              └──────────────────┘
///
/// Throws std::invalid_argument (naming the block) when `value` is empty or has a
/// non-finite element: a NaN set-point is always a bug, and the simulator would only
/// report it later, far from its cause.
class ConstantSource final : public LeafSystem {
 public:
  ConstantSource(std::string name, Eigen::VectorXd value);
  /// `size` copies of the scalar `value`.
  ConstantSource(std::string name, double value, int size = 1);

  const Eigen::VectorXd& value() const { return value_; }

 private:
  void DeclareY();

  Eigen::VectorXd value_;
};

}  // namespace rled
