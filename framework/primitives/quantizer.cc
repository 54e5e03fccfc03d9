#include "rled/framework/primitives/quantizer.h"

#include <cmath>
#include <utility>

#include "rled/framework/primitives/primitive_checks.h"

namespace rled {

Quantizer::Quantizer(std::string name, Eigen::VectorXd step, QuantizerRounding rounding)
    : LeafSystem(std::move(name)), step_(std::move(step)), rounding_(rounding) {
  Declare();
}

Quantizer::Quantizer(std::string name, double step, int size, QuantizerRounding rounding)
    : LeafSystem(std::move(name)), rounding_(rounding) {
  CheckSize("Quantizer", get_name(), "size", size);
  step_ = Eigen::VectorXd::Constant(size, step);
  Declare();
}

void Quantizer::Declare() {
  CheckSize("Quantizer", get_name(), "step size", step_.size());
  for (Eigen::Index i = 0; i < step_.size(); ++i) {
    const std::string what = "step[" + std::to_string(i) + "]";
    CheckFinite("Quantizer", get_name(), what, step_[i]);
    if (step_[i] <= 0)
      ThrowInvalidArgument("Quantizer", get_name(), what + " = " + FormatNumber(step_[i]) + " must be > 0");
  }
  const int size = static_cast<int>(step_.size());
  u_ = &DeclareInputPort("u", size);
  // A lambda capturing only `this`, inlined into std::function's invoker (see gain.cc).
  DeclareOutputPort("y", size, [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
    const Eigen::VectorXd& u = u_->Eval(context);
    if (rounding_ == QuantizerRounding::kNearest) {
      for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = step_[i] * std::round(u[i] / step_[i]);
    } else {
      for (Eigen::Index i = 0; i < y.size(); ++i) y[i] = step_[i] * std::floor(u[i] / step_[i]);
    }
  }, PortDependencies::AllInputs());
}

}  // namespace rled
