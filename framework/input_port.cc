#include "rled/framework/input_port.h"

#include <stdexcept>

#include "rled/framework/context.h"
#include "rled/framework/system.h"

namespace rled {

const Eigen::VectorXd& InputPort::EvalOrThrow(const Context& context) const {
  system_->ValidateContext(context);  // throws for a foreign context
  throw std::logic_error("Eval: " + Describe() +
                         " is neither connected nor fixed (use FixValue() to test a block on its own)");
}

void InputPort::FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  system_->ValidateContext(*context);
  context->FixInputPort(index_, value);
}

std::string InputPort::Describe() const {
  return "input '" + name_ + "' (" + std::to_string(index_) + ") of '" + system_->GetPath() + "'";
}

}  // namespace rled
