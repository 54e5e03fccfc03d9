#include "rled/framework/integrators/explicit_euler_integrator.h"

#include "rled/framework/context.h"
#include "rled/framework/integrators/integrator_util.h"

namespace rled {

ExplicitEulerIntegrator::ExplicitEulerIntegrator(double step_size)
    : FixedStepIntegrator("euler", step_size) {}

std::string ExplicitEulerIntegrator::name() const { return "euler"; }

void ExplicitEulerIntegrator::DoInitialize() {
  x_.resize(num_states());
  xdot_.resize(num_states());
}

void ExplicitEulerIntegrator::DoStep(double t_stop) {
  const double t = context().get_time();
  const internal::FixedStep step = internal::ChooseFixedStep(t, t_stop, step_size());
  // Copy: EvalDerivatives writes the context's state, which must not alias x_.
  x_ = context().get_continuous_state();
  if (num_states() > 0) {
    EvalDerivatives(t, x_, xdot_);
    x_ += step.h * xdot_;
  }
  AcceptStep(step.t_end, x_);
}

}  // namespace rled
