#include "rled/systems/manipulator/joint_lock.h"

#include <functional>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/systems/manipulator/crba.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/gravity.h"
#include "rled/systems/manipulator/jacobian.h"
#include "rled/systems/manipulator/workspace.h"
#include "test_panda_arm.h"
#include "test_utilities.h"

namespace rled::manipulator {
namespace {

using ::testing::MatchesRegex;

using testing::MessageOf;

// The reduced chain against the full chain at the inserted q (the independent truth: the
// full chain's own algorithms): FK, J's free columns, M's free submatrix, g's free entries.
void ExpectReducedMatchesFull(const Chain& full, const std::vector<std::pair<int, double>>& locks, std::mt19937& rng) {
  const JointLock lock(full, locks);
  const Chain& reduced = lock.reduced_chain();
  ASSERT_EQ(reduced.num_joints(), full.num_joints() - static_cast<int>(locks.size()));
  Workspace<double> ws_full(full), ws_reduced(reduced);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVectord q_free = testing::RandomJointVector(rng, reduced.num_joints(), 2.0);
    const JointVectord q = lock.ExpandPosition(q_free);
    for (const auto& [i, value] : locks) ASSERT_EQ(q[i], value);
    EXPECT_EQ(lock.Reduce(q), q_free);

    const Eigen::Isometry3d T_full = ToolPose(full, ws_full, q);
    const Eigen::Isometry3d T_reduced = ToolPose(reduced, ws_reduced, q_free);
    EXPECT_LT((T_full.matrix() - T_reduced.matrix()).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial;

    const Jacobiand J_full = ComputeJacobian(full, ws_full, q);
    const Jacobiand J_reduced = ComputeJacobian(reduced, ws_reduced, q_free);
    const JointMatrixd M_full = Crba(full, ws_full, q);
    const JointMatrixd M_reduced = Crba(reduced, ws_reduced, q_free);
    const JointVectord g_full = GravityTorques(full, ws_full, q);
    const JointVectord g_reduced = GravityTorques(reduced, ws_reduced, q_free);
    const std::vector<int>& free = lock.free_joints();
    for (size_t a = 0; a < free.size(); ++a) {
      const int k = static_cast<int>(a);
      EXPECT_LT((J_full.col(free[a]) - J_reduced.col(k)).cwiseAbs().maxCoeff(), 1e-12) << "column " << free[a];
      EXPECT_NEAR(g_full[free[a]], g_reduced[k], 1e-12 * std::max(1.0, std::abs(g_full[free[a]])));
      for (size_t b = 0; b < free.size(); ++b) {
        EXPECT_NEAR(M_full(free[a], free[b]), M_reduced(k, static_cast<int>(b)), 1e-12)
            << "M(" << free[a] << ", " << free[b] << ")";
      }
    }
  }
}

TEST(JointLockTest, ReducedChainIsTheFullChainAtTheLockedValues) {
  std::mt19937 rng(7);
  for (const bool prismatic : {false, true}) {
    const Chain full = testing::RandomGeneralChain(rng, 7, prismatic);
    SCOPED_TRACE(full.name());
    ExpectReducedMatchesFull(full, {{0, 0.4}}, rng);           // first: its link joins the base
    ExpectReducedMatchesFull(full, {{2, -1.1}}, rng);          // middle
    ExpectReducedMatchesFull(full, {{6, 0.9}}, rng);           // last: the tool hangs from it
    ExpectReducedMatchesFull(full, {{4, 0.3}, {3, -0.2}}, rng);  // two adjacent, given out of order
    ExpectReducedMatchesFull(full, {{1, 0.7}, {5, -0.6}, {6, 1.3}}, rng);
  }
}

TEST(JointLockTest, PandaWithJoint7LockedHasSixJointsNamedAsTheFreeOnes) {
  const Chain panda = testing::panda_arm::MakeChain();
  const JointLock lock(panda, {{6, 0.785398}});
  ASSERT_EQ(lock.reduced_chain().num_joints(), 6);
  EXPECT_EQ(lock.free_joints(), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(lock.reduced_chain().joint(i).name, panda.joint(i).name);
  std::mt19937 rng(3);
  ExpectReducedMatchesFull(panda, {{2, 0.0}}, rng);
  // ExpandRate zeroes the locked entries.
  JointVectord rate(6);
  rate << 1, 2, 3, 4, 5, 6;
  JointVectord expected(7);
  expected << 1, 2, 3, 4, 5, 6, 0;
  EXPECT_EQ(lock.ExpandRate(rate), expected);
}

TEST(JointLockTest, ErrorsNameTheJoint) {
  const Chain panda = testing::panda_arm::MakeChain();
  EXPECT_THAT(MessageOf([&] { JointLock(panda, {{7, 0.0}}); }),
              MatchesRegex("JointLock: chain 'panda': joint index 7 .0-based. is outside 0..6"));
  EXPECT_THAT(MessageOf([&] { JointLock(panda, {{-1, 0.0}}); }), MatchesRegex(".*joint index -1 .*outside 0..6"));
  EXPECT_THAT(MessageOf([&] { JointLock(panda, {{2, 0.0}, {2, 0.1}}); }),
              MatchesRegex("JointLock: joint 3 'panda_joint3' of chain 'panda': locked twice"));
  EXPECT_THAT(MessageOf([&] { JointLock(panda, {{3, 0.0}}); }),
              MatchesRegex("JointLock: joint 4 'panda_joint4' of chain 'panda': the locked value 0 is outside the "
                           "joint's limits \\[-3.0718, -0.0698\\]"));
  EXPECT_THAT(MessageOf([&] { JointLock(panda, {{0, std::nan("")}}); }),
              MatchesRegex(".*joint 1 'panda_joint1'.*the locked value nan is not finite"));
  std::vector<std::pair<int, double>> all;
  for (int i = 0; i < 7; ++i) all.emplace_back(i, 0.0);
  all[3].second = -1.0;
  EXPECT_THAT(MessageOf([&] { JointLock(panda, all); }),
              MatchesRegex("JointLock: chain 'panda': locking 7 of its 7 joints leaves none free"));
  const JointLock lock(panda, {{6, 0.0}});
  EXPECT_THAT(MessageOf([&] { lock.ExpandRate(JointVectord::Zero(7)); }),
              MatchesRegex(".*a reduced joint vector has 7 entries, the reduced chain 6 joints"));
}

}  // namespace
}  // namespace rled::manipulator
