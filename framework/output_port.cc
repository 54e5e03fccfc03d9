#include "rled/framework/output_port.h"

#include "rled/framework/system.h"

namespace rled {

void OutputPort::Calc(const Context& context, Eigen::Ref<Eigen::VectorXd> out) const {
  system_->CalcOutput(context, index_, out);
}

Eigen::VectorXd OutputPort::Eval(const Context& context) const {
  Eigen::VectorXd value(size_);
  system_->CalcOutput(context, index_, value);
  return value;
}

std::string OutputPort::Describe() const {
  return "output '" + name_ + "' (" + std::to_string(index_) + ") of '" + system_->GetPath() + "'";
}

}  // namespace rled
