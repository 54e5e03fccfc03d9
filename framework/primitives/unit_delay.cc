#include "rled/framework/primitives/unit_delay.h"

#include <utility>

#include "rled/framework/primitives/primitive_checks.h"

namespace rled {

UnitDelay::UnitDelay(std::string name, int delay, double period, int size, double offset)
    : LeafSystem(std::move(name)), delay_(delay), period_(period), offset_(offset) {
  CheckSize("UnitDelay", get_name(), "size", size);
  Declare(Eigen::VectorXd::Zero(size));
}

UnitDelay::UnitDelay(std::string name, int delay, double period, Eigen::VectorXd initial_value, double offset)
    : LeafSystem(std::move(name)), delay_(delay), period_(period), offset_(offset) {
  CheckSize("UnitDelay", get_name(), "initial value size", initial_value.size());
  for (Eigen::Index i = 0; i < initial_value.size(); ++i)
    CheckFinite("UnitDelay", get_name(), "initial value[" + std::to_string(i) + "]", initial_value[i]);
  Declare(initial_value);
}

void UnitDelay::Declare(const Eigen::VectorXd& initial_value) {
  if (delay_ < 1)
    ThrowInvalidArgument("UnitDelay", get_name(), "delay = " + std::to_string(delay_) + " must be >= 1 samples");
  CheckFinite("UnitDelay", get_name(), "period", period_);
  if (period_ <= 0)
    ThrowInvalidArgument("UnitDelay", get_name(), "period = " + FormatNumber(period_) + " must be > 0");
  CheckFinite("UnitDelay", get_name(), "offset", offset_);
  if (offset_ < 0)
    ThrowInvalidArgument("UnitDelay", get_name(), "offset = " + FormatNumber(offset_) + " must be >= 0");
  const int n = static_cast<int>(initial_value.size());
  u_ = &DeclareInputPort("u", n);
  DeclareOutputPort("y", n, [n](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
    y = context.get_discrete_state().head(n);
  }, PortDependencies::State());
  DeclareDiscreteState(initial_value.replicate(delay_ + 1, 1));
  // The sample: drop the oldest slot, shift the rest towards it, store the input now.
  // `next` is a separate buffer from the state, so the shift does not alias.
  DeclarePeriodicDiscreteUpdate(period_, offset_, [this, n](const Context& context, Eigen::Ref<Eigen::VectorXd> next) {
    const auto state = context.get_discrete_state();
    const Eigen::Index kept = static_cast<Eigen::Index>(delay_) * n;
    next.head(kept) = state.tail(kept);
    next.tail(n) = u_->Eval(context);
  });
}

}  // namespace rled
