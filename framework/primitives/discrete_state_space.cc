#include "rled/framework/primitives/discrete_state_space.h"

#include <utility>

#include "rled/framework/primitives/primitive_checks.h"

namespace rled {

DiscreteStateSpace::DiscreteStateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                       Eigen::MatrixXd D, double period, double offset)
    : DiscreteStateSpace(std::move(name), std::move(A), std::move(B), std::move(C), std::move(D), period,
                         Eigen::VectorXd(), offset) {}

DiscreteStateSpace::DiscreteStateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                                       Eigen::MatrixXd D, double period, Eigen::VectorXd x0, double offset)
    : LeafSystem(std::move(name)),
      A_(std::move(A)),
      B_(std::move(B)),
      C_(std::move(C)),
      D_(std::move(D)),
      period_(period),
      offset_(offset) {
  CheckSize("DiscreteStateSpace", get_name(), "A.rows() (the state size)", A_.rows());
  CheckSize("DiscreteStateSpace", get_name(), "B.cols() (the input size)", B_.cols());
  CheckSize("DiscreteStateSpace", get_name(), "C.rows() (the output size)", C_.rows());
  const Eigen::Index n = A_.rows();
  const Eigen::Index m = B_.cols();
  const Eigen::Index p = C_.rows();
  CheckMatrix("A", A_, n, n);
  CheckMatrix("B", B_, n, m);
  CheckMatrix("C", C_, p, n);
  CheckMatrix("D", D_, p, m);
  if (x0.size() == 0) x0 = Eigen::VectorXd::Zero(n);
  if (x0.size() != n)
    ThrowInvalidArgument("DiscreteStateSpace", get_name(),
                         "x0 has size " + std::to_string(x0.size()) + "; expected " + std::to_string(n) +
                             " (A.rows())");
  for (Eigen::Index i = 0; i < n; ++i)
    CheckFinite("DiscreteStateSpace", get_name(), "x0[" + std::to_string(i) + "]", x0[i]);
  CheckFinite("DiscreteStateSpace", get_name(), "period", period_);
  if (period_ <= 0)
    ThrowInvalidArgument("DiscreteStateSpace", get_name(), "period = " + FormatNumber(period_) + " must be > 0");
  CheckFinite("DiscreteStateSpace", get_name(), "offset", offset_);
  if (offset_ < 0)
    ThrowInvalidArgument("DiscreteStateSpace", get_name(), "offset = " + FormatNumber(offset_) + " must be >= 0");

  u_ = &DeclareInputPort("u", static_cast<int>(m));
  // noalias: y, x and u are different buffers; without it Eigen would evaluate each
  // product into a temporary (an allocation per step).
  if (D_.isZero(0.0)) {
    DeclareOutputPort("y", static_cast<int>(p), [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
      y.noalias() = C_ * context.get_discrete_state();
    }, PortDependencies::State());
  } else {
    DeclareOutputPort("y", static_cast<int>(p), [this](const Context& context, Eigen::Ref<Eigen::VectorXd> y) {
      y.noalias() = C_ * context.get_discrete_state();
      y.noalias() += D_ * u_->Eval(context);
    }, PortDependencies::State() | PortDependencies::AllInputs());
  }
  DeclareDiscreteState(x0);
  DeclarePeriodicDiscreteUpdate(period_, offset_, [this](const Context& context, Eigen::Ref<Eigen::VectorXd> next) {
    next.noalias() = A_ * context.get_discrete_state();
    next.noalias() += B_ * u_->Eval(context);
  });
}

void DiscreteStateSpace::CheckMatrix(const char* what, const Eigen::MatrixXd& M, Eigen::Index rows,
                                     Eigen::Index cols) const {
  if (M.rows() != rows || M.cols() != cols)
    ThrowInvalidArgument("DiscreteStateSpace", get_name(),
                         std::string(what) + " is " + std::to_string(M.rows()) + " x " + std::to_string(M.cols()) +
                             "; expected " + std::to_string(rows) + " x " + std::to_string(cols));
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      CheckFinite("DiscreteStateSpace", get_name(),
                  std::string(what) + "(" + std::to_string(i) + "," + std::to_string(j) + ")", M(i, j));
}

}  // namespace rled
