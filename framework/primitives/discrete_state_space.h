#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// A linear discrete-time system sampled every `period` seconds from `offset`:
///   x_{j+1} = A x_j + B u(t_j),     y = C x + D u.
/// x_{j+1} is the state on (t_j, t_{j+1}]: the Simulator applies the sample due at t_j
/// before the output there is read (the timing of ZeroOrderHold), so y on (t_j, t_{j+1}]
/// is C x_{j+1} + D u. A digital filter is this block with the matrices of its
/// difference equation.
///
///              ┌──────────────────────────┐
///   u   ───▶   │  DiscreteStateSpace      │ ───▶ y     (state; input only if D ≠ 0)
///              │  state: x (size A.rows())│
///              └──────────────────────────┘
///
/// y reads the input only when D has a nonzero entry: a D = 0 filter (a strictly proper
/// one) breaks an algebraic loop as a ZeroOrderHold does.
class DiscreteStateSpace final : public LeafSystem {
 public:
  /// A is n x n (n >= 1), B n x m (m >= 1), C p x n (p >= 1), D p x m; all entries finite;
  /// `period` > 0 and finite, `offset` >= 0 and finite. The initial state is zero.
  DiscreteStateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
                     double period, double offset = 0.0);
  /// The initial state is `x0` (size n, finite).
  DiscreteStateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D,
                     double period, Eigen::VectorXd x0, double offset = 0.0);

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::MatrixXd& D() const { return D_; }
  double period() const { return period_; }
  double offset() const { return offset_; }

 private:
  void CheckMatrix(const char* what, const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols) const;

  Eigen::MatrixXd A_, B_, C_, D_;
  double period_;
  double offset_;
  const InputPort* u_ = nullptr;
};

}  // namespace rled
