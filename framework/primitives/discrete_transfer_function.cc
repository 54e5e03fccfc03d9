#include "rled/framework/primitives/discrete_transfer_function.h"

#include <utility>

#include "rled/framework/argument_checks.h"

namespace rled {

StateSpaceMatrices DiscreteTransferFunctionRealization(const std::string& name,
                                                       const Eigen::Ref<const Eigen::VectorXd>& numerator,
                                                       const Eigen::Ref<const Eigen::VectorXd>& denominator) {
  constexpr const char* kClass = "DiscreteTransferFunction";
  if (denominator.size() < 2)
    ThrowInvalidArgument(kClass, name,
                         "denominator has " + std::to_string(denominator.size()) +
                             " coefficients; needs at least 2 (order >= 1; a filter of order 0 is a Gain)");
  if (numerator.size() < 1 || numerator.size() > denominator.size())
    ThrowInvalidArgument(kClass, name,
                         "numerator has " + std::to_string(numerator.size()) + " coefficients; needs 1 to " +
                             std::to_string(denominator.size()) + " (no more than the denominator: a causal filter)");
  for (Eigen::Index i = 0; i < denominator.size(); ++i)
    CheckFinite(kClass, name, "denominator[" + std::to_string(i) + "]", denominator[i]);
  for (Eigen::Index i = 0; i < numerator.size(); ++i)
    CheckFinite(kClass, name, "numerator[" + std::to_string(i) + "]", numerator[i]);
  if (denominator[0] == 0.0) ThrowInvalidArgument(kClass, name, "denominator[0] = 0; the leading coefficient must be nonzero");

  const Eigen::Index n = denominator.size() - 1;
  const Eigen::VectorXd a = denominator / denominator[0];
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.head(numerator.size()) = numerator / denominator[0];

  StateSpaceMatrices m;
  m.A = Eigen::MatrixXd::Zero(n, n);
  m.A.row(0) = -a.tail(n).transpose();
  m.A.bottomLeftCorner(n - 1, n - 1).setIdentity();
  m.B = Eigen::MatrixXd::Zero(n, 1);
  m.B(0, 0) = 1.0;
  m.C = (b.tail(n) - b[0] * a.tail(n)).transpose();
  m.D = Eigen::MatrixXd::Constant(1, 1, b[0]);
  return m;
}

std::unique_ptr<DiscreteStateSpace> MakeDiscreteTransferFunction(std::string name,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& numerator,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& denominator,
                                                                 double period, double offset) {
  StateSpaceMatrices m = DiscreteTransferFunctionRealization(name, numerator, denominator);
  return std::make_unique<DiscreteStateSpace>(std::move(name), std::move(m.A), std::move(m.B), std::move(m.C),
                                              std::move(m.D), period, offset);
}

}  // namespace rled
