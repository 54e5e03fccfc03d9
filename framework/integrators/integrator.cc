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
  dense_start_ = dense_end_ = std::numeric_limits<double>::quiet_NaN();
  DoInitialize();
}

void Integrator::Reset() {
  dense_start_ = dense_end_ = std::numeric_limits<double>::quiet_NaN();
  DoReset();
}

void Integrator::CalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const {
  if (!supports_dense_output()) {
    throw std::logic_error("Integrator '" + name() + "': CalcDenseOutput() without dense output");
  }
  if (!(dense_start_ <= dense_end_)) {
    throw std::logic_error("Integrator '" + name() + "': CalcDenseOutput() with no accepted step to interpolate");
  }
  if (!(t >= dense_start_ && t <= dense_end_)) {
    throw std::out_of_range("Integrator '" + name() + "': CalcDenseOutput(" + FormatNumber(t) +
                            ") outside the last step [" + FormatNumber(dense_start_) + ", " +
                            FormatNumber(dense_end_) + "]");
  }
  if (x.size() != num_states_) {
    throw std::invalid_argument("Integrator '" + name() + "': CalcDenseOutput() into " +
                                std::to_string(x.size()) + " elements, the state has " + std::to_string(num_states_));
  }
  DoCalcDenseOutput(t, x);
}

void Integrator::DoCalcDenseOutput(double /*t*/, Eigen::Ref<Eigen::VectorXd> /*x*/) const {
  throw std::logic_error("Integrator '" + name() + "': DoCalcDenseOutput() not implemented");
}

void Integrator::Step(double t_stop) {
  if (system_ == nullptr) throw std::logic_error("Integrator '" + name() + "': Step() before Initialize()");
  dense_start_ = dense_end_ = std::numeric_limits<double>::quiet_NaN();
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
  // The interpolant covers [dense_start_, t] when the method set its start.
  dense_end_ = dense_start_ <= t ? t : std::numeric_limits<double>::quiet_NaN();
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
