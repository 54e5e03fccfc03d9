#include "rled/framework/integrators/integrator.h"
#include "rled/framework/number_format.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rled/framework/context.h"
#include "rled/framework/error.h"
#include "rled/framework/integrators/integrator_util.h"
#include "rled/framework/system.h"

namespace rled {
Integrator::~Integrator() = default;

void Integrator::Initialize(const System& system, Context* context) {
  system.ValidateContext(*context);
  if (!context->is_root()) {
    throw std::logic_error("Integrator '" + name() + "': needs the root context, got a subcontext of '" +
                           context->get_system().GetPath() + "'");
  }
  system_ = &system;
  context_ = context;
  num_states_ = system.num_continuous_states();
  statistics_ = {};  // `extra` too: DoInitialize() names them again
  last_non_finite_ = {};
  DoInitialize();
}

void Integrator::Step(double t_stop) {
  if (system_ == nullptr) throw std::logic_error("Integrator '" + name() + "': Step() before Initialize()");
  if (!(t_stop > context_->get_time())) {
    throw std::invalid_argument("Integrator '" + name() + "': Step(" + FormatNumber(t_stop) +
                                ") does not lie after the current time " + FormatNumber(context_->get_time()));
  }
  DoStep(t_stop);
}

bool Integrator::TryEvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> xdot) {
  context_->SetTime(t);
  context_->get_mutable_continuous_state() = x;
  system_->CalcTimeDerivatives(*context_, xdot);
  ++statistics_.derivative_evaluations;
  if (xdot.allFinite()) return true;
  Eigen::Index bad = 0;
  while (bad < xdot.size() && std::isfinite(xdot[bad])) ++bad;
  last_non_finite_ = {static_cast<int>(bad), t, xdot[bad]};
  return false;
}

void Integrator::EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> xdot) {
  if (!TryEvalDerivatives(t, x, xdot)) {
    throw SimulationError(DescribeNonFiniteDerivative(last_non_finite_), t, system_->GetPath());
  }
}

std::string Integrator::DescribeNonFiniteDerivative(const NonFiniteDerivative& bad) const {
  if (bad.index < 0) return "no non-finite derivative";
  return "the time derivative of " + system_->DescribeContinuousState(bad.index) + " is " +
         (std::isnan(bad.value) ? "NaN" : "infinite") + " at t = " + FormatNumber(bad.t) + " s (integrator '" +
         name() + "')";
}

void Integrator::AcceptStep(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  context_->SetTime(t);
  context_->get_mutable_continuous_state() = x;
  ++statistics_.steps;
}

FixedStepIntegrator::FixedStepIntegrator(const char* name, double step_size) : step_size_(step_size) {
  if (!(step_size > 0.0) || !std::isfinite(step_size)) {
    throw std::invalid_argument(std::string("integrator '") + name + "': step_size = " +
                                internal::FormatShortest(step_size) + " s; it must be positive and finite");
  }
}

}  // namespace rled
