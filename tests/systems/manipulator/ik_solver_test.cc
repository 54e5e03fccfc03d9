// The IK block's solvers (ik_solver.h) on a 6-joint arm of no closed-form class
// (tests/diagrams/data/offset_wrist.urdf: joint 5 off joint 4's axis): the numeric solver
// LevenbergMarquardtIkSolver against the generating q, Ipopt (NumericIkSolver) and the
// forward kinematics; its scratch, allocations and failure messages.
#include "rled/systems/manipulator/ik_solver.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/jacobian.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/operational_space.h"
#include "rled/systems/manipulator/opw_inverse_kinematics.h"
#include "rled/systems/manipulator/ur_inverse_kinematics.h"
#include "rled/systems/manipulator/workspace.h"
#include "rled/systems/parsers/load_robot.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled::manipulator {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::ThrowsMessage;

Chain OffsetWristArm() {
  return parsers::LoadRobot(std::string(RLED_SOURCE_DIR) + "/tests/diagrams/data/offset_wrist.urdf", "base_link",
                            "tool0")
      .chain;
}

// The largest difference between two poses: position (m) and rotation-matrix entries.
double PoseDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).cwiseAbs().maxCoeff(),
                  (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

// Random q around a bent-elbow posture, keeping those whose Jacobian is well conditioned
// (cond J < 50) and whose π/4 box (SeedNear) holds none of the arm's singular postures:
// the elbow straight or folded (q3 near −0.09 rad or π − 0.09 rad) and the wrist's q5 = 0
// or π. Across one of them a
// seed leads to another solution (the elbow or the wrist flipped) with good reason; the
// IK block's reference, a q_d of the same path, is on the same side as q_d unless the
// path went through the singularity, where J⁻¹ fails.
class OffsetWristIkTest : public ::testing::Test {
 protected:
  OffsetWristIkTest() : chain_(OffsetWristArm()), ws_(chain_), solver_(chain_) {}

  JointVectord RandomPosture() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vector6d centre = (Vector6d() << 0.0, 0.5, 1.6, 0.0, 1.2, 0.0).finished();
    for (;;) {
      JointVectord q(6);
      for (int j = 0; j < 6; ++j) q[j] = centre[j] + (j == 2 ? 0.7 : 1.2) * u(rng_);
      if (q[2] < 0.9 || q[2] > 2.2 || q[4] < 0.95 || q[4] > 2.19) continue;
      const Matrix6d J = ComputeJacobian(chain_, ws_, q);
      if (JacobianConditionNumber(J) < 50) return q;
    }
  }
  // A seed anywhere in the box ‖seed − q‖∞ ≤ π/4 (how far the IK block lets its unwrap
  // reference be from q_d for an analytic solver; beyond the LM solver's declared seed
  // distance), or in the ball ‖seed − q‖ ≤ π/4.
  JointVectord SeedNear(const JointVectord& q, bool ball = false) {
    std::uniform_real_distribution<double> u(-std::numbers::pi / 4, std::numbers::pi / 4);
    for (;;) {
      JointVectord offset(6);
      for (int j = 0; j < 6; ++j) offset[j] = u(rng_);
      if (!ball || offset.norm() <= std::numbers::pi / 4) return q + offset;
    }
  }

  Chain chain_;
  Workspace<double> ws_;
  LevenbergMarquardtIkSolver solver_;
  std::mt19937 rng_{13};
};

TEST_F(OffsetWristIkTest, TheArmHasNoClosedForm) {
  EXPECT_THROW(OpwInverseKinematics{chain_}, std::invalid_argument);
  EXPECT_THROW(UrInverseKinematics{chain_}, std::invalid_argument);
  EXPECT_THAT(solver_.Describe(), HasSubstr("Levenberg"));
  EXPECT_EQ(solver_.num_joints(), 6);
}

// From any seed within π/4 (2-norm) of the generating q, the solver returns that q to
// 1e-10 rad, and FK reproduces the pose to 1e-12: the same q_d whichever unwrap reference
// the block holds.
TEST_F(OffsetWristIkTest, EverySeedWithinAQuarterTurnGivesTheGeneratingQ) {
  const std::unique_ptr<IkSolver::Scratch> scratch = solver_.MakeScratch();
  ASSERT_NE(scratch, nullptr);
  double worst_q = 0.0, worst_pose = 0.0;
  for (int posture = 0; posture < 200; ++posture) {
    const JointVectord q_true = RandomPosture();
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q_true);
    for (int s = 0; s < 50; ++s) {
      JointVectord q(6);
      std::string why;
      ASSERT_TRUE(solver_.Solve(pose, SeedNear(q_true, true), scratch.get(), q, why)) << why;
      worst_q = std::max(worst_q, (q - q_true).cwiseAbs().maxCoeff());
      worst_pose = std::max(worst_pose, PoseDifference(ToolPose(chain_, ws_, q), pose));
    }
  }
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_pose, 1e-12);
}

// Every joint within π/4, the box: its corners are 1.9 rad from q, and another solution
// (the elbow flipped) can be about as near them. Every solve converges to a solution of
// the pose; it is the generating q but for a few corners (measured: 1 seed in 10,000
// here, 4 in 100,000), where the seed is about as near the elbow-flipped solution.
TEST_F(OffsetWristIkTest, EverySeedWithinAQuarterTurnPerJointGivesASolutionAndMostlyTheGeneratingOne) {
  const std::unique_ptr<IkSolver::Scratch> scratch = solver_.MakeScratch();
  double worst_pose = 0.0;
  int others = 0;
  for (int posture = 0; posture < 200; ++posture) {
    const JointVectord q_true = RandomPosture();
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q_true);
    for (int s = 0; s < 50; ++s) {
      const JointVectord seed = SeedNear(q_true);
      JointVectord q(6);
      std::string why;
      ASSERT_TRUE(solver_.Solve(pose, seed, scratch.get(), q, why)) << why;
      worst_pose = std::max(worst_pose, PoseDifference(ToolPose(chain_, ws_, q), pose));
      if ((q - q_true).cwiseAbs().maxCoeff() > 1e-10) ++others;
    }
  }
  EXPECT_LT(worst_pose, 1e-12);
  EXPECT_LE(others, 5) << "of 10,000";
}

// The seed distance the LM solver declares (max_seed_offset, the box ‖seed − q‖∞ ≤ r):
// from 100,000 random seeds in that box around 500 random postures, every solve returns
// the generating q to 1e-10 rad, on the offset-wrist arm and on the Panda with joint 3
// locked (the IK block's reduced chain for diagrams/scenarios/panda_operational.yaml);
// so do those of the 0.5 rad box, the margin, and in the 0.6 rad box some do not.
// Postures as RandomPosture: within 1.2 rad of a bent-elbow centre, cond J < 50, and r
// inside the joint limits; the offset-wrist arm's away from its singular postures.
int BranchChangesInTheSeedBox(const Chain& chain, const Vector6d& centre, bool offset_wrist, double r,
                              int& failures) {
  Workspace<double> ws(chain);
  const LevenbergMarquardtIkSolver solver(chain);
  const std::unique_ptr<IkSolver::Scratch> scratch = solver.MakeScratch();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(-r, r);
  int others = 0;
  failures = 0;
  for (int posture = 0; posture < 500; ++posture) {
    JointVectord q_true(6);
    for (;;) {
      for (int j = 0; j < 6; ++j) q_true[j] = centre[j] + (offset_wrist && j == 2 ? 0.7 : 1.2) * u(rng);
      if (offset_wrist && (q_true[2] < 0.9 || q_true[2] > 2.2 || q_true[4] < 0.95 || q_true[4] > 2.19)) continue;
      if (((q_true - chain.lower_limits()).array() < r).any() || ((chain.upper_limits() - q_true).array() < r).any()) {
        continue;
      }
      if (JacobianConditionNumber(ComputeJacobian(chain, ws, q_true)) < 50) break;
    }
    const Eigen::Isometry3d pose = ToolPose(chain, ws, q_true);
    for (int s = 0; s < 200; ++s) {
      JointVectord seed(6);
      for (int j = 0; j < 6; ++j) seed[j] = q_true[j] + v(rng);
      JointVectord q(6);
      std::string why;
      if (!solver.Solve(pose, seed, scratch.get(), q, why)) {
        ++failures;
      } else if ((q - q_true).cwiseAbs().maxCoeff() > 1e-10) {
        ++others;
      }
    }
  }
  return others;
}

TEST(LevenbergMarquardtSeedDistanceTest, NoSeedWithinTheDeclaredDistanceReachesAnotherBranch) {
  const double r = LevenbergMarquardtIkSolver(OffsetWristArm()).max_seed_offset();
  EXPECT_EQ(r, LevenbergMarquardtIkSolver::kMaxSeedOffset);
  int failures = 0;
  EXPECT_EQ(BranchChangesInTheSeedBox(OffsetWristArm(), (Vector6d() << 0.0, 0.5, 1.6, 0.0, 1.2, 0.0).finished(),
                                      true, r, failures),
            0)
      << "of 100,000, offset-wrist arm";
  EXPECT_EQ(failures, 0);
  const Chain panda = LockJoints(
      parsers::LoadRobot(std::string(RLED_SOURCE_DIR) + "/diagrams/robots/panda.urdf", "panda_link0", "panda_link8")
          .chain,
      {{2, 0.0}});
  // Centred on the ready posture (Franka's, joint 3 removed).
  const Vector6d ready = (Vector6d() << 0.0, -std::numbers::pi / 4, -3 * std::numbers::pi / 4, 0.0,
                          std::numbers::pi / 2, std::numbers::pi / 4).finished();
  EXPECT_EQ(BranchChangesInTheSeedBox(panda, ready, false, r, failures), 0) << "of 100,000, Panda";
  EXPECT_EQ(failures, 0);
  // The margin: none in the 0.5 rad box either, while in the box of 2r branch changes
  // begin (the count can fail).
  EXPECT_EQ(BranchChangesInTheSeedBox(OffsetWristArm(), (Vector6d() << 0.0, 0.5, 1.6, 0.0, 1.2, 0.0).finished(),
                                      true, 0.5, failures),
            0)
      << "of 100,000, offset-wrist arm, 0.5 rad";
  EXPECT_EQ(BranchChangesInTheSeedBox(panda, ready, false, 0.5, failures), 0) << "of 100,000, Panda, 0.5 rad";
  EXPECT_GT(BranchChangesInTheSeedBox(panda, ready, false, 2 * r, failures), 0) << "of 100,000, Panda, 2r";
}

// A peer: Ipopt's solution from the same seed (tolerance about 1e-9) is the same q.
TEST_F(OffsetWristIkTest, AgreesWithIpoptFromTheSameSeed) {
  const NumericIkSolver ipopt(chain_);
  EXPECT_EQ(ipopt.MakeScratch(), nullptr);
  for (int posture = 0; posture < 5; ++posture) {
    const JointVectord q_true = RandomPosture();
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q_true);
    const JointVectord seed = SeedNear(q_true);
    JointVectord q_lm(6), q_ipopt(6);
    std::string why;
    ASSERT_TRUE(solver_.Solve(pose, seed, q_lm, why)) << why;
    ASSERT_TRUE(ipopt.Solve(pose, seed, nullptr, q_ipopt, why)) << why;
    EXPECT_LT((q_lm - q_ipopt).cwiseAbs().maxCoeff(), 1e-6) << "posture " << posture;
    EXPECT_LT((q_lm - q_true).cwiseAbs().maxCoeff(), 1e-10) << "posture " << posture;
  }
}

TEST_F(OffsetWristIkTest, SolvesWithoutAllocating) {
  if (!rled::testing::CountsMalloc()) GTEST_SKIP() << rled::testing::kMallocCountUnavailable;
  const JointVectord q_true = RandomPosture();
  const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q_true);
  const JointVectord seed = SeedNear(q_true);
  const std::unique_ptr<IkSolver::Scratch> scratch = solver_.MakeScratch();
  JointVectord q(6);
  std::string why;
  bool solved = true;
  {
    rled::testing::ScopedAllocationCount allocations;
    for (int k = 0; k < 10; ++k) solved = solved && solver_.Solve(pose, seed, scratch.get(), q, why);
    EXPECT_EQ(allocations.count(), 0u);
  }
  EXPECT_TRUE(solved) << why;
}

// The joint limits hold: with joint 1 limited to ±0.1 rad, a pose that needs q1 = 0.4
// fails, naming the status and the joint; a pose within reach of no posture is a local
// minimum; a pose that is no rotation is refused with its reason.
TEST_F(OffsetWristIkTest, FailuresSayWhy) {
  std::vector<Segment> segments = chain_.segments();
  segments[0].joint.lower_limit = -0.1;
  segments[0].joint.upper_limit = 0.1;
  const Chain limited("limited", segments, chain_.tool_in_last_link());
  const LevenbergMarquardtIkSolver solver(limited);
  JointVectord q_true(6);
  q_true << 0.4, 0.5, 1.3, 0.2, 1.2, 0.1;
  const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q_true);
  JointVectord seed = q_true;
  seed[0] = 0.0;
  JointVectord q(6);
  std::string why;
  EXPECT_FALSE(solver.Solve(pose, seed, q, why));
  EXPECT_THAT(why, MatchesRegex("the numeric IK \\(Levenberg–Marquardt from the seed\\) did not converge: held at a"
                                " joint limit: .*; joint 1 'j1' of chain 'limited' at its limit \\[-0.1, 0.1\\] rad"));

  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0.0, 0.5);
  EXPECT_FALSE(solver_.Solve(far, q_true, q, why));
  EXPECT_THAT(why, MatchesRegex("the numeric IK \\(Levenberg–Marquardt from the seed\\) did not converge: (local"
                                " minimum of the pose error|maximum iterations): position error [0-9.]+ m, .*"));

  Eigen::Isometry3d skewed = pose;
  skewed.linear()(0, 1) += 1e-3;
  EXPECT_FALSE(solver_.Solve(skewed, q_true, q, why));
  EXPECT_THAT(why, HasSubstr("LevenbergMarquardtIkSolver"));
  EXPECT_THAT(why, HasSubstr("orthonormal"));
}

// A scratch is checked: Solve takes only one its own solver made (null, or another
// solver's, whose workspace belongs to another chain, is an error), and a seed of the
// wrong size is refused by the interface.
TEST_F(OffsetWristIkTest, ScratchAndSeedAreChecked) {
  const Eigen::Isometry3d pose = ToolPose(chain_, ws_, RandomPosture());
  const LevenbergMarquardtIkSolver other(chain_);
  const std::unique_ptr<IkSolver::Scratch> others = other.MakeScratch();
  JointVectord q(6);
  std::string why;
  const JointVectord seed = JointVectord::Zero(6);
  EXPECT_THAT([&] { solver_.Solve(pose, seed, nullptr, q, why); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "LevenbergMarquardtIkSolver: Solve needs a scratch made by this solver's MakeScratch, got null")));
  EXPECT_THAT([&] { solver_.Solve(pose, seed, others.get(), q, why); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(".*MakeScratch, got another solver's")));
  EXPECT_THAT([&] { solver_.Solve(pose, JointVectord::Zero(5), q, why); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "IkSolver numeric \\(Levenberg–Marquardt from the seed\\): the seed has 5 entries, the arm 6 joints")));
  LmIkOptions bad = LevenbergMarquardtIkSolver::BlockOptions();
  bad.position_tolerance = 0.0;
  EXPECT_THAT([&] { LevenbergMarquardtIkSolver solver(chain_, bad); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("LevenbergMarquardtIkSolver")));
}

// IkScratch, the holder of a per-context record: a copy makes its own scratch.
TEST_F(OffsetWristIkTest, ACopiedScratchHolderHasItsOwnScratch) {
  const auto solver = std::make_shared<const LevenbergMarquardtIkSolver>(chain_);
  const IkScratch a(solver);
  const IkScratch b(a);
  IkScratch c(solver);
  c = a;
  ASSERT_NE(a.get(), nullptr);
  EXPECT_NE(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_NE(b.get(), c.get());
  IkSolver::Scratch* const held = c.get();
  const IkScratch moved(std::move(c));
  EXPECT_EQ(moved.get(), held);
  // A solver that needs none gives null, and so do its holders.
  const IkScratch none(std::make_shared<const NumericIkSolver>(chain_));
  EXPECT_EQ(IkScratch(none).get(), nullptr);
}

}  // namespace
}  // namespace rled::manipulator
