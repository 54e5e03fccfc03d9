#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/integrators/integrator.h"

namespace rled {

/// Explicit (forward) Euler, x_{n+1} = x_n + h f(t_n, x_n): first order, one
/// derivative evaluation per step. For tests, cross-checks and very cheap
/// non-stiff loops; halving h halves the global error.
///
/// A step is min(h, t_stop − t); when the remaining interval is at most 1% longer
/// than h the step is stretched to land on t_stop rather than leave a sliver.
class ExplicitEulerIntegrator final : public FixedStepIntegrator {
 public:
  /// `step_size` > 0 and finite, or std::invalid_argument.
  explicit ExplicitEulerIntegrator(double step_size);

  /// "euler".
  std::string name() const override;

 private:
  void DoInitialize() override;
  void DoStep(double t_stop) override;

  Eigen::VectorXd x_;
  Eigen::VectorXd xdot_;
};

}  // namespace rled
