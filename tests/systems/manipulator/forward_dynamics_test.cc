#include "rled/systems/manipulator/forward_dynamics.h"

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/systems/manipulator/paper_arm.h"
#include "test_utilities.h"

namespace rled::manipulator {
namespace {

class ForwardDynamicsTest : public ::testing::TestWithParam<int> {
 protected:
  static Chain MakeChain(int which) {
    if (which == 0) return paper_arm::MakeChain();
    std::mt19937 rng(51);
    return testing::RandomGeneralChain(rng, 9);
  }
  Chain chain_ = MakeChain(GetParam());
  Workspace<double> ws_{chain_};
};

// RNEA(q, q̇, FD(q, q̇, τ)) = τ, with and without friction.
TEST_P(ForwardDynamicsTest, InvertsRnea) {
  std::mt19937 rng(52);
  const int n = chain_.num_joints();
  for (const Friction friction : {Friction::kExcluded, Friction::kIncluded}) {
    for (int trial = 0; trial < 100; ++trial) {
      const JointVectord q = testing::RandomJointVector(rng, n, 3.1);
      const JointVectord v = testing::RandomJointVector(rng, n, 2.0);
      const JointVectord tau = testing::RandomJointVector(rng, n, 50.0);
      const JointVectord a = ForwardDynamics(chain_, ws_, q, v, tau, friction);
      const JointVectord tau_back = Rnea(chain_, ws_, q, v, a, friction);
      EXPECT_LT((tau_back - tau).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
      // The stored factor reproduces M.
      const JointMatrixd L = ws_.cholesky_factor.triangularView<Eigen::Lower>();
      EXPECT_LT((L * L.transpose() - ws_.mass_matrix).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PaperArmAndGeneralChain, ForwardDynamicsTest, ::testing::Values(0, 1));

TEST(ForwardDynamicsErrorsTest, WrongTorqueSizeNamesIt) {
  const Chain chain = paper_arm::MakeChain();
  Workspace<double> ws(chain);
  const JointVectord zero = JointVectord::Zero(6);
  EXPECT_THAT([&] { ForwardDynamics(chain, ws, zero, zero, JointVectord::Zero(7)); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("ForwardDynamics: tau has size 7 but chain 'paper arm' has 6 joints")));
}

}  // namespace
}  // namespace rled::manipulator
