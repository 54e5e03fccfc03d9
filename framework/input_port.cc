#include "rled/framework/input_port.h"

#include <stdexcept>

#include "rled/framework/context.h"
#include "rled/framework/system.h"

namespace rled {

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  if (&context.get_system() != system_) system_->ValidateContext(context);
  const Eigen::VectorXd* source = context.get_input_source(index_);
  if (source == nullptr) {
    throw std::logic_error("Eval: " + Describe() +
                           " is neither connected nor fixed (use FixValue() to test a block on its own)");
  }
  return *source;
}

void InputPort::FixValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const {
  system_->ValidateContext(*context);
  context->FixInputPort(index_, value);
}

std::string InputPort::Describe() const {
  return "input '" + name_ + "' (" + std::to_string(index_) + ") of '" + system_->GetPath() + "'";
}

}  // namespace rled
