#include "rled/framework/primitives/rate_limiter.h"

#include <initializer_list>
#include <string>
#include <utility>

#include "rled/framework/primitives/primitive_checks.h"

namespace rled {

RateLimiter::RateLimiter(std::string name, double period, Eigen::VectorXd rising_rate, Eigen::VectorXd falling_rate,
                         Eigen::VectorXd initial_value, double offset)
    : LeafSystem(std::move(name)),
      period_(period),
      offset_(offset),
      rising_rate_(std::move(rising_rate)),
      falling_rate_(std::move(falling_rate)) {
  Declare(initial_value);
}

RateLimiter::RateLimiter(std::string name, double period, double rising_rate, double falling_rate, int size,
                         double offset)
    : LeafSystem(std::move(name)), period_(period), offset_(offset) {
  CheckSize("RateLimiter", get_name(), "size", size);
  rising_rate_ = Eigen::VectorXd::Constant(size, rising_rate);
  falling_rate_ = Eigen::VectorXd::Constant(size, falling_rate);
  Declare(Eigen::VectorXd::Zero(size));
}

void RateLimiter::Declare(const Eigen::VectorXd& initial_value) {
  const char* cls = "RateLimiter";
  CheckFinite(cls, get_name(), "period", period_);
  if (period_ <= 0) ThrowInvalidArgument(cls, get_name(), "period = " + FormatNumber(period_) + " must be > 0");
  CheckFinite(cls, get_name(), "offset", offset_);
  if (offset_ < 0) ThrowInvalidArgument(cls, get_name(), "offset = " + FormatNumber(offset_) + " must be >= 0");
  CheckSize(cls, get_name(), "initial value size", initial_value.size());
  CheckAllFinite(cls, get_name(), "initial value", initial_value);
  const Eigen::Index size = initial_value.size();
  for (const auto& [what, rate] : {std::pair<const char*, const Eigen::VectorXd*>{"rising rate", &rising_rate_},
                                   std::pair<const char*, const Eigen::VectorXd*>{"falling rate", &falling_rate_}}) {
    if (rate->size() != size)
      ThrowInvalidArgument(cls, get_name(),
                           std::string(what) + " has size " + std::to_string(rate->size()) +
                               " but the initial value has size " + std::to_string(size));
    for (Eigen::Index i = 0; i < size; ++i) {
      const std::string element = std::string(what) + "[" + std::to_string(i) + "]";
      CheckFinite(cls, get_name(), element, (*rate)[i]);
      if ((*rate)[i] <= 0)
        ThrowInvalidArgument(cls, get_name(), element + " = " + FormatNumber((*rate)[i]) + " must be > 0");
    }
  }
  max_rise_ = rising_rate_ * period_;
  max_fall_ = falling_rate_ * period_;

  u_ = &DeclareInputPort("u", static_cast<int>(size));
  // Lambdas capturing only `this`, inlined into std::function's invoker (see gain.cc).
  DeclareOutputPort("y", static_cast<int>(size), [](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
    y = context.get_discrete_state();
  }, PortDependencies::State());
  DeclareDiscreteState(initial_value);
  DeclarePeriodicDiscreteUpdate(period_, offset_, [this](const Context& context, Eigen::Ref<Eigen::VectorXd> next) {
    const Eigen::VectorXd& u = u_->Eval(context);
    const auto x = context.get_discrete_state();
    for (Eigen::Index i = 0; i < next.size(); ++i) {
      const double change = u[i] - x[i];
      // Comparisons, so that a NaN change fails both and the NaN input is taken.
      next[i] = change > max_rise_[i] ? x[i] + max_rise_[i] : (change < -max_fall_[i] ? x[i] - max_fall_[i] : u[i]);
    }
  });
}

}  // namespace rled
