#include "rled/framework/integrators/integrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rled/framework/context.h"
#include "rled/framework/error.h"
#include "rled/framework/system.h"

namespace rled {
namespace {

std::string FormatTime(double t) {
  std::ostringstream s;
  s.precision(17);
  s << t;
  return s.str();
}

}  // namespace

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
  statistics_ = {};
  DoInitialize();
}

void Integrator::Step(double t_stop) {
  if (system_ == nullptr) throw std::logic_error("Integrator '" + name() + "': Step() before Initialize()");
  if (!(t_stop > context_->get_time())) {
    throw std::invalid_argument("Integrator '" + name() + "': Step(" + FormatTime(t_stop) +
                                ") does not lie after the current time " + FormatTime(context_->get_time()));
  }
  DoStep(t_stop);
}

void Integrator::EvalDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> xdot) {
  context_->SetTime(t);
  context_->get_mutable_continuous_state() = x;
  system_->CalcTimeDerivatives(*context_, xdot);
  ++statistics_.derivative_evaluations;
  if (!xdot.allFinite()) {
    Eigen::Index bad = 0;
    while (bad < xdot.size() && std::isfinite(xdot[bad])) ++bad;
    const double value = xdot[bad];
    throw SimulationError("the time derivative of " + system_->DescribeContinuousState(static_cast<int>(bad)) +
                              " is " + (std::isnan(value) ? "NaN" : "infinite") + " at t = " + FormatTime(t) +
                              " s (integrator '" + name() + "')",
                          t, system_->GetPath());
  }
}

void Integrator::AcceptStep(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  context_->SetTime(t);
  context_->get_mutable_continuous_state() = x;
  ++statistics_.steps;
}

FixedStepIntegrator::FixedStepIntegrator(const char* name, double step_size) : step_size_(step_size) {
  if (!(step_size > 0.0) || !std::isfinite(step_size)) {
    throw std::invalid_argument(std::string("integrator '") + name + "': step_size = " + std::to_string(step_size) +
                                " s; it must be positive and finite");
  }
}

}  // namespace rled
