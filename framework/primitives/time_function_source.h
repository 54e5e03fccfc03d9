#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// A signal given as a function of time, y = f(t) (a reference trajectory, a test
/// excitation). `f` writes into the preallocated output, so a non-allocating `f`
/// keeps the whole evaluation allocation-free.
///
///              ┌──────────────────────┐
///              │  TimeFunctionSource  │ ───▶ y     (depends on time only: no feedthrough)
///              └──────────────────────┘
///
/// @code
/// rled::TimeFunctionSource chirp("chirp", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) {
///   y[0] = std::sin(t * t);
/// });
/// @endcode
class TimeFunctionSource final : public LeafSystem {
 public:
  using Function = std::function<void(double t, Eigen::Ref<Eigen::VectorXd> y)>;

  /// `size` >= 1 and a callable `f`, or std::invalid_argument naming the block.
  TimeFunctionSource(std::string name, int size, Function f);

 private:
  Function f_;
};

}  // namespace rled
