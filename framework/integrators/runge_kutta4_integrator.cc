#include "rled/framework/integrators/runge_kutta4_integrator.h"

#include "rled/framework/context.h"
#include "rled/framework/integrators/integrator_util.h"

namespace rled {

RungeKutta4Integrator::RungeKutta4Integrator(double step_size)
    : FixedStepIntegrator("rk4", step_size) {}

std::string RungeKutta4Integrator::name() const { return "rk4"; }

void RungeKutta4Integrator::DoInitialize() {
  const int n = num_states();
  x0_.resize(n);
  stage_.resize(n);
  k1_.resize(n);
  k2_.resize(n);
  k3_.resize(n);
  k4_.resize(n);
}

void RungeKutta4Integrator::DoStep(double t_stop) {
  const double t = context().get_time();
  const internal::FixedStep step = internal::ChooseFixedStep(t, t_stop, step_size());
  const double h = step.h;
  x0_ = context().get_continuous_state();
  if (num_states() == 0) {
    AcceptStep(step.t_end, x0_);
    return;
  }
  // Every expression below evaluates into preallocated storage (no temporaries):
  // Eigen fuses the sums, and no right-hand side aliases its destination.
  EvalDerivatives(t, x0_, k1_);
  stage_ = x0_ + (0.5 * h) * k1_;
  EvalDerivatives(t + 0.5 * h, stage_, k2_);
  stage_ = x0_ + (0.5 * h) * k2_;
  EvalDerivatives(t + 0.5 * h, stage_, k3_);
  stage_ = x0_ + h * k3_;
  EvalDerivatives(step.t_end, stage_, k4_);
  stage_ = x0_ + (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  AcceptStep(step.t_end, stage_);
}

}  // namespace rled
