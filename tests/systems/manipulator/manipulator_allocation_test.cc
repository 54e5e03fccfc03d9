// No heap allocation inside the algorithms once the workspace exists, counted by
// tests/support/allocation_counter (operator new and, with glibc, malloc: Eigen allocates
// with malloc).
#include <vector>

#include <gtest/gtest.h>

#include "rled/systems/manipulator/coriolis.h"
#include "rled/systems/manipulator/crba.h"
#include "rled/systems/manipulator/forward_dynamics.h"
#include "rled/systems/manipulator/gravity.h"
#include "rled/systems/manipulator/inverse_kinematics.h"
#include "rled/systems/manipulator/mass_matrix_product.h"
#include "rled/systems/manipulator/jacobian_derivatives.h"
#include "rled/systems/manipulator/operational_space.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/rnea.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled::manipulator {
namespace {

TEST(AllocationTest, AlgorithmsDoNotAllocate) {
  const Chain chain = paper_arm::MakeChain();
  Workspace<double> ws(chain);
  const GeometricInverseKinematics ik = paper_arm::MakeInverseKinematics();
  JointVectord q(6), v(6), a(6);
  q << 0.3, 0.9, -0.5, 0.4, -1.0, 0.2;
  v << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  a << 1, 2, 3, -1, -2, -3;
  const Eigen::Isometry3d pose = ToolPose(chain, ws, q);
  rled::testing::ScopedAllocationCount allocations;
  ForwardKinematics(chain, ws, q);
  ComputeJacobian(chain, ws, q);
  ComputeJacobianTimeDerivative(chain, ws, q, v);
  ComputeJacobianSecondTimeDerivative(chain, ws, q, v, a);
  JacobianTimeDerivativeTimesVelocity(chain, ws, q, v);
  Rnea(chain, ws, q, v, a, Friction::kIncluded);
  Crba(chain, ws, q);
  CoriolisMatrix(chain, ws, q, v);
  GravityTorques(chain, ws, q);
  MassMatrixTimes(chain, ws, q, a);
  ForwardDynamics(chain, ws, q, v, a);
  ForwardDynamics(chain, ws, q, v, a, Friction::kIncluded);
  Aba(chain, ws, q, v, a);
  CrbaForwardDynamics(chain, ws, q, v, a);
  const IkResult result = ik.Solve(pose);
  const Vector6d q6 = q;
  OperationalToJointSpace(chain, ws, q6, Vector6d::Ones(), Vector6d::Ones(), Vector6d::Ones());
  EXPECT_EQ(allocations.count(), 0u);
  EXPECT_EQ(result.status, IkStatus::kSolved);
  // The counter counts: a vector allocates.
  std::vector<double> probe(10);
  EXPECT_GT(allocations.count(), 0u);
}

}  // namespace
}  // namespace rled::manipulator
