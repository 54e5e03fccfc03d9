#include "rled/systems/manipulator/operational_space.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "rled/systems/manipulator/jacobian_derivatives.h"

namespace rled::manipulator {

double JacobianConditionNumber(const Matrix6d& J) {
  const Vector6d sigma = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
  if (sigma[5] <= 0.0) return std::numeric_limits<double>::infinity();
  return sigma[0] / sigma[5];
}

JointSpaceMotion OperationalToJointSpace(const Chain& chain, Workspace<double>& ws, const Eigen::Ref<const Vector6d>& q,
                                         const Vector6d& twist, const Vector6d& acceleration,
                                         const std::optional<Vector6d>& jerk,
                                         const OperationalToJointOptions& options) {
  const char* kName = "OperationalToJointSpace";
  if (chain.num_joints() != 6) {
    throw std::invalid_argument(std::string(kName) + ": chain '" + chain.name() + "' has " +
                                std::to_string(chain.num_joints()) + " joints; J must be square (6 joints)");
  }
  internal::CheckWorkspace(chain, ws, kName);
  internal::CheckJointVector(chain, q, "q", kName);
  internal::CheckFiniteVector(twist, 6, "twist", kName);
  internal::CheckFiniteVector(acceleration, 6, "acceleration", kName);
  if (jerk) internal::CheckFiniteVector(*jerk, 6, "jerk", kName);

  ws.q = q;
  internal::ForwardKinematicsUnchecked(ws);
  internal::JacobianUnchecked(ws);
  const Matrix6d J = ws.jacobian;
  const Eigen::PartialPivLU<Matrix6d> lu(J);
  // The LU's reciprocal condition estimate (1-norm) screens cheaply; near the threshold
  // the exact 2-norm condition number decides and goes into the error.
  const double rcond = lu.rcond();
  if (!(rcond > 0.0) || 1.0 / rcond > options.max_condition_number / 100.0) {
    const double condition = JacobianConditionNumber(J);
    if (!(condition <= options.max_condition_number)) {
      std::ostringstream message;
      message << kName << ": the Jacobian of chain '" << chain.name() << "' is "
              << (std::isinf(condition) ? "singular" : "ill-conditioned") << " at q = [" << q.transpose()
              << "] (condition number " << condition << " > " << options.max_condition_number << ")";
      throw IllConditionedJacobianError(message.str(), condition);
    }
  }
  JointSpaceMotion out;
  out.velocity = lu.solve(twist);
  ws.v = out.velocity;
  internal::VelocityRecursion(ws);
  internal::JacobianDotUnchecked(ws);
  const Matrix6d J_dot = ws.jacobian_dot;
  out.acceleration = lu.solve(acceleration - J_dot * out.velocity);
  if (jerk) {
    ws.a = out.acceleration;
    internal::AccelerationRecursion(ws, true);
    internal::JacobianDdotUnchecked(ws);
    const Matrix6d J_ddot = ws.jacobian_ddot;
    out.jerk = lu.solve(*jerk - 2.0 * J_dot * out.acceleration - J_ddot * out.velocity);
  }
  return out;
}

}  // namespace rled::manipulator
