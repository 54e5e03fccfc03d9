#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/integrators/integrator.h"

namespace rled {

/// The classical fourth-order Runge–Kutta method (Kutta 1901), four derivative
/// evaluations per step:
///   k1 = f(t, x),              k2 = f(t + h/2, x + h/2 k1),
///   k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3),
///   x_{n+1} = x_n + h/6 (k1 + 2 k2 + 2 k3 + k4).
/// Halving h divides the global error by about 16. No error estimate: choose h
/// from the fastest time constant (stable for h |λ| ≲ 2.78 on the real axis).
///
/// A step is min(h, t_stop − t); when the remaining interval is at most 1% longer
/// than h the step is stretched to land on t_stop rather than leave a sliver.
class RungeKutta4Integrator final : public FixedStepIntegrator {
 public:
  /// `step_size` > 0 and finite, or std::invalid_argument.
  explicit RungeKutta4Integrator(double step_size);

  /// "rk4".
  std::string name() const override;

 private:
  void DoInitialize() override;
  void DoStep(double t_stop) override;

  Eigen::VectorXd x0_;     // state at the start of the step
  Eigen::VectorXd stage_;  // argument of the next evaluation
  Eigen::VectorXd k1_, k2_, k3_, k4_;
};

}  // namespace rled
