#include "rled/systems/manipulator/joint_space_reference.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/error.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/jacobian.h"
#include "rled/systems/manipulator/jacobian_derivatives.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/paper_arm.h"
#include "rled/systems/manipulator/workspace.h"
#include "rled/systems/parsers/load_robot.h"
#include "rled/systems/trajectories/operational_trajectory.h"
#include "rled/tests/support/allocation_counter.h"

namespace rled::manipulator {
namespace {

using Eigen::VectorXd;
using ::testing::MatchesRegex;

class JointSpaceReferenceTest : public ::testing::Test {
 protected:
  explicit JointSpaceReferenceTest(bool with_jerk = true)
      : chain_(paper_arm::MakeChain()),
        block_("ik", chain_, paper_arm::MakeInverseKinematics(), Options(with_jerk)),
        context_(block_.CreateDefaultContext()),
        trajectory_(trajectories::PaperTrajectory()),
        ws_(chain_) {}

  static JointSpaceReferenceOptions Options(bool with_jerk) {
    JointSpaceReferenceOptions options;
    options.with_jerk = with_jerk;
    return options;
  }

  // Fixes the inputs to the paper path at t and sets the context's time.
  void FixAt(double t) {
    const trajectories::TrajectorySample x = trajectory_.Evaluate(t);
    FixPose(t, x.position, x.rotation, x.twist, x.acceleration, x.jerk);
  }
  void FixPose(double t, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Vector6d& twist,
               const Vector6d& acceleration, const Vector6d& jerk) {
    context_->SetTime(t);
    block_.GetInputPort("position").FixValue(context_.get(), p);
    block_.GetInputPort("rotation").FixValue(context_.get(), Eigen::Map<const VectorXd>(R.data(), 9));
    block_.GetInputPort("twist").FixValue(context_.get(), twist);
    block_.GetInputPort("acceleration").FixValue(context_.get(), acceleration);
    if (block_.HasInputPort("jerk")) block_.GetInputPort("jerk").FixValue(context_.get(), jerk);
  }
  VectorXd Out(const char* name) {
    VectorXd y(6);
    block_.GetOutputPort(name).Calc(*context_, y);
    return y;
  }
  // What the simulator does at an update time.
  void Update() {
    VectorXd next = context_->get_discrete_state();
    block_.CalcDiscreteUpdate(*context_, next);
    context_->SetDiscreteState(next);
  }

  Chain chain_;
  JointSpaceReference block_;
  std::unique_ptr<Context> context_;
  trajectories::OperationalTrajectory trajectory_;
  Workspace<double> ws_;
};

TEST_F(JointSpaceReferenceTest, SatisfiesTheJacobianRelations) {
  for (double t : {0.3, 1.0, 2.7, 3.9, 5.5, 6.6}) {
    FixAt(t);
    const trajectories::TrajectorySample x = trajectory_.Evaluate(t);
    const VectorXd q = Out("q_d"), qd = Out("qdot_d"), qdd = Out("qddot_d"), qddd = Out("qdddot_d");
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q);
    EXPECT_LT((pose.translation() - x.position).norm(), 1e-12) << "t = " << t;
    EXPECT_LT((pose.linear() - x.rotation).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
    ComputeJacobianSecondTimeDerivative(chain_, ws_, q, qd, qdd);
    const Jacobiand J = ws_.jacobian, Jd = ws_.jacobian_dot, Jdd = ws_.jacobian_ddot;
    // docs/model.md §1: J q̇_d = ẋ_d, J q̈_d + J̇ q̇_d = ẍ_d, J q⃛_d + 2 J̇ q̈_d + J̈ q̇_d = x⃛_d.
    EXPECT_LT((J * qd - x.twist).cwiseAbs().maxCoeff(), 1e-12) << "t = " << t;
    EXPECT_LT((J * qdd + Jd * qd - x.acceleration).cwiseAbs().maxCoeff(), 1e-11) << "t = " << t;
    EXPECT_LT((J * qddd + 2 * Jd * qdd + Jdd * qd - x.jerk).cwiseAbs().maxCoeff(), 1e-10) << "t = " << t;
  }
}

TEST_F(JointSpaceReferenceTest, TracksSolutionTwoAlongThePaperPathContinuously) {
  const GeometricInverseKinematics ik = paper_arm::MakeInverseKinematics();
  VectorXd previous;
  double worst_pose_error = 0.0, worst_jump = 0.0;
  for (int k = 0; k <= 8000; ++k) {  // 1 ms, the block's unwrap period
    const double t = 1e-3 * k;
    FixAt(t);
    const VectorXd q = Out("q_d");
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q);
    const trajectories::TrajectorySample x = trajectory_.Evaluate(t);
    worst_pose_error = std::max({worst_pose_error, (pose.translation() - x.position).norm(),
                                 (pose.linear() - x.rotation).cwiseAbs().maxCoeff()});
    // Solution 2 (+,+,−): the wrist is on its − branch.
    const IkResult result = ik.Solve(pose);
    ASSERT_EQ(result.status, IkStatus::kSolved) << "t = " << t;
    const Vector6d wrapped = q.unaryExpr([](double a) { return WrapAngle(a); });
    EXPECT_LT((result.solution(2) - wrapped).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
    if (k > 0) worst_jump = std::max(worst_jump, (q - previous).cwiseAbs().maxCoeff());
    previous = q;
    Update();
  }
  EXPECT_LT(worst_pose_error, 1e-12);
  EXPECT_LT(worst_jump, 0.01);  // joint speeds stay under 1.3 rad/s (docs/model.md §4)
}

TEST_F(JointSpaceReferenceTest, OutputsDoNotDependOnEvaluationOrder) {
  FixAt(1.0);
  Update();
  FixAt(1.0009);
  const VectorXd late = Out("q_d");
  FixAt(1.0002);
  const VectorXd early = Out("qdot_d");
  FixAt(1.0009);
  EXPECT_EQ(Out("q_d"), late);
  FixAt(1.0002);
  EXPECT_EQ(Out("qdot_d"), early);
}

// With caching disabled (Context::DisableCaching) every evaluation computes: the outputs
// are those of the kept record bit for bit, asked in any order and again at a time.
TEST_F(JointSpaceReferenceTest, CachingDisabledGivesTheBitsOfTheKeptRecord) {
  std::vector<std::vector<VectorXd>> kept;
  for (const bool caching : {true, false}) {
    if (!caching) {
      context_ = block_.CreateDefaultContext();
      context_->DisableCaching();
    }
    std::vector<VectorXd> outputs;
    for (double t : {0.5, 0.5, 1.25, 2.0, 1.25}) {
      FixAt(t);
      for (const char* name : {"qdddot_d", "q_d", "qddot_d", "qdot_d", "q_d"}) outputs.push_back(Out(name));
      Update();
    }
    kept.push_back(outputs);
  }
  ASSERT_EQ(kept[0].size(), kept[1].size());
  for (size_t i = 0; i < kept[0].size(); ++i) EXPECT_EQ(kept[0][i], kept[1][i]) << "output " << i;
  EXPECT_NE(kept[0][0], kept[0][10]) << "the times must differ in their outputs";
}

TEST_F(JointSpaceReferenceTest, UnwrapsToTheBranchNearestTheReference) {
  FixAt(0.0);
  const VectorXd q = Out("q_d");
  Eigen::VectorXd reference(7);
  reference << 1.0, (q + VectorXd::Constant(6, 2 * std::numbers::pi) + VectorXd::Constant(6, 0.1));
  context_->SetDiscreteState(reference);
  EXPECT_LT((Out("q_d") - (q + VectorXd::Constant(6, 2 * std::numbers::pi))).cwiseAbs().maxCoeff(), 1e-12);
}

// The update moves the reference only when a joint is π/4 away from it, so that the
// simulator keeps the integrator's history at most update times; moving it must leave
// q_d exactly where it was.
TEST_F(JointSpaceReferenceTest, UpdateKeepsANearReferenceAndMovesAFarOneWithoutMovingQd) {
  FixAt(1.0);
  Update();
  const VectorXd first = context_->get_discrete_state();
  FixAt(1.1);  // joints move by < 0.13 rad in 0.1 s on the paper path
  Update();
  EXPECT_EQ(context_->get_discrete_state(), first);

  const VectorXd q = Out("q_d");
  VectorXd far(7);
  far << 1.0, q;
  far[1 + 3] += 0.9;  // joint 4 is 0.9 rad > π/4 from the reference
  context_->SetDiscreteState(far);
  EXPECT_LT((Out("q_d") - q).cwiseAbs().maxCoeff(), 1e-12);
  Update();
  EXPECT_LT((context_->get_discrete_state().tail(6) - q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((Out("q_d") - q).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(JointSpaceReferenceTest, AJointNearTheBranchFlipAtAnUpdateIsAnErrorNamingIt) {
  FixAt(2.0);
  const VectorXd q = Out("q_d");
  VectorXd far(7);
  far << 1.0, q;
  far[1 + 4] -= 2.5;  // joint 5: 2.5 rad ≥ 3π/4, too close to π to tell the branch
  context_->SetDiscreteState(far);
  EXPECT_THAT([&] { Update(); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(
                  "JointSpaceReference 'ik' at t = 2 s: joint 5 of q_d is 2.5 rad from its unwrap reference .*"
                  "shorten unwrap_period")));
}

TEST_F(JointSpaceReferenceTest, UnreachablePoseIsASimulationErrorWithTimeCauseAndPath) {
  FixPose(0.25, Eigen::Vector3d(2.0, 0.0, 0.3), trajectory_.Rotation(0.0), Vector6d::Zero(), Vector6d::Zero(),
          Vector6d::Zero());
  try {
    Out("q_d");
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_THAT(e.what(), MatchesRegex("JointSpaceReference 'ik' at t = 0.25 s: the desired pose has no usable IK "
                                       "solution 2 \\(unreachable: .*beyond the arm's reach.*\\)"));
    EXPECT_DOUBLE_EQ(e.time(), 0.25);
    EXPECT_EQ(e.system_path(), "ik");
  }
}

TEST_F(JointSpaceReferenceTest, SingularWristIsASimulationError) {
  VectorXd q(6);
  q << 0.0, std::numbers::pi / 2, 0.0, 0.0, 0.0, 0.0;  // q5 = 0 (docs/model.md §1)
  const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q);
  FixPose(1.5, pose.translation(), pose.linear(), Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero());
  EXPECT_THAT([&] { Out("qdot_d"); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(".*at t = 1.5 s: .*singular \\(wrist\\).*")));
}

TEST_F(JointSpaceReferenceTest, IllConditionedJacobianIsASimulationErrorWithTheConditionNumber) {
  VectorXd q(6);
  q << 0.2, 1.4, -0.3, 0.4, 2e-8, 0.1;  // just off the wrist singularity: the IK still solves
  const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q);
  FixPose(2.0, pose.translation(), pose.linear(), Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero());
  EXPECT_THAT([&] { Out("qdot_d"); },
              ::testing::ThrowsMessage<SimulationError>(
                  MatchesRegex("JointSpaceReference 'ik' at t = 2 s: the Jacobian at q_d is ill-conditioned "
                               "\\(condition number [0-9.e+]+ > 1e\\+08\\).*")));
}

TEST_F(JointSpaceReferenceTest, EvaluationsAllocateNothing) {
  FixAt(2.5);
  Out("q_d");
  VectorXd y(6);
  rled::testing::ScopedAllocationCount allocations;
  for (int k = 0; k < 10; ++k) {
    context_->SetTime(2.5 + 1e-4 * k);  // a new key: recomputes
    for (int port = 0; port < 4; ++port) block_.get_output_port(port).Calc(*context_, y);
  }
  EXPECT_EQ(allocations.count(), 0u);
}

class JointSpaceReferenceWithoutJerkTest : public JointSpaceReferenceTest {
 protected:
  JointSpaceReferenceWithoutJerkTest() : JointSpaceReferenceTest(false) {}
};

TEST_F(JointSpaceReferenceWithoutJerkTest, HasNoJerkInputAndAZeroJerkOutput) {
  EXPECT_FALSE(block_.HasInputPort("jerk"));
  FixAt(3.0);
  EXPECT_EQ(Out("qdddot_d"), VectorXd::Zero(6));
  EXPECT_GT(Out("qdot_d").norm(), 0.1);
}

TEST(JointSpaceReferenceConstructionTest, BadOptionsNameTheBlock) {
  JointSpaceReferenceOptions options;
  options.solution_number = 9;
  EXPECT_THAT([&] { JointSpaceReference("r", paper_arm::MakeChain(), paper_arm::MakeInverseKinematics(), options); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("JointSpaceReference 'r': solution_number must be 1..8, got 9")));
}

// A solver that records the seed it is given and answers a fixed q, or fails.
class FakeSolver final : public IkSolver {
 public:
  explicit FakeSolver(int n, bool fail = false) : n_(n), fail_(fail) {}
  int num_joints() const override { return n_; }
  std::string Describe() const override { return "fake"; }
  double max_seed_offset() const override { return std::numeric_limits<double>::infinity(); }

 protected:
  bool DoSolve(const Eigen::Isometry3d&, const JointVectord& seed, Scratch*, JointVectord& q,
               std::string& why) const override {
    last_seed = seed;
    if (fail_) {
      why = "the fake solver fails";
      return false;
    }
    q = JointVectord::Constant(n_, 0.25);
    return true;
  }

 public:
  mutable JointVectord last_seed;

 private:
  int n_;
  bool fail_;
};

TEST(JointSpaceReferenceSolverTest, TheSolverIsSeededWithTheUnwrapReferenceAndItsFailureNamed) {
  JointSpaceReferenceOptions options;
  options.initial_reference = Vector6d::Constant(0.5);
  auto solver = std::make_shared<FakeSolver>(6);
  const JointSpaceReference block("numeric", paper_arm::MakeChain(), solver, options);
  auto context = block.CreateDefaultContext();
  const trajectories::TrajectorySample x = trajectories::PaperTrajectory().Evaluate(0.0);
  block.GetInputPort("position").FixValue(context.get(), x.position);
  block.GetInputPort("rotation").FixValue(context.get(), Eigen::Map<const VectorXd>(x.rotation.data(), 9));
  block.GetInputPort("twist").FixValue(context.get(), x.twist);
  block.GetInputPort("acceleration").FixValue(context.get(), x.acceleration);
  VectorXd q(6);
  block.GetOutputPort("q_d").Calc(*context, q);
  EXPECT_EQ(q, VectorXd::Constant(6, 0.25));
  EXPECT_EQ(VectorXd(solver->last_seed), VectorXd::Constant(6, 0.5));

  const JointSpaceReference failing("numeric", paper_arm::MakeChain(), std::make_shared<FakeSolver>(6, true), options);
  auto failing_context = failing.CreateDefaultContext();
  failing_context->SetTime(0.25);
  for (const char* port : {"position", "rotation", "twist", "acceleration"}) {
    failing.GetInputPort(port).FixValue(failing_context.get(), block.GetInputPort(port).Eval(*context));
  }
  EXPECT_THAT([&] { failing.GetOutputPort("q_d").Calc(*failing_context, q); },
              ::testing::ThrowsMessage<SimulationError>(
                  MatchesRegex("JointSpaceReference 'numeric' at t = 0.25 s: the fake solver fails")));
  EXPECT_THAT([] { JointSpaceReference("r", paper_arm::MakeChain(), std::make_shared<FakeSolver>(7)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "JointSpaceReference 'r': the IK solver (fake) has 7 joints, the chain 6")));
}

// The paper's arm with a joint inserted after joint `after` (0-based): identity placement
// and link frame, massless, about x. Locked at 0 it is the paper's arm, whose analytic IK
// then serves the reduced chain.
Chain PaperArmWithExtraJoint(int after) {
  const Chain paper = paper_arm::MakeChain();
  std::vector<Segment> segments = paper.segments();
  Segment extra;
  extra.joint.name = "extra";
  extra.joint.axis = Eigen::Vector3d::UnitX();
  extra.joint.lower_limit = -1.0;
  extra.joint.upper_limit = 1.0;
  segments.insert(segments.begin() + after + 1, extra);
  return Chain("paper arm + 1", std::move(segments), paper.tool_in_last_link(), paper.gravity());
}

void FixPaperPathAt(const JointSpaceReference& block, Context* context, double t) {
  const trajectories::TrajectorySample x = trajectories::PaperTrajectory().Evaluate(t);
  context->SetTime(t);
  block.GetInputPort("position").FixValue(context, x.position);
  block.GetInputPort("rotation").FixValue(context, Eigen::Map<const VectorXd>(x.rotation.data(), 9));
  block.GetInputPort("twist").FixValue(context, x.twist);
  block.GetInputPort("acceleration").FixValue(context, x.acceleration);
  if (block.HasInputPort("jerk")) block.GetInputPort("jerk").FixValue(context, x.jerk);
}

TEST(JointSpaceReferenceLockedTest, ALockedJointAtZeroOfAnInsertedJointGivesThePaperBlocksOutputsWithItInserted) {
  JointSpaceReferenceOptions options;
  options.with_jerk = true;
  const JointSpaceReference paper("paper", paper_arm::MakeChain(), paper_arm::MakeInverseKinematics(), options);
  for (const int after : {0, 2, 5}) {
    SCOPED_TRACE("extra joint after joint " + std::to_string(after + 1));
    JointSpaceReferenceOptions locked_options = options;
    locked_options.locked_joints = {{after + 1, 0.0}};
    const JointSpaceReference locked("locked", PaperArmWithExtraJoint(after), paper_arm::MakeInverseKinematics(),
                                     locked_options);
    ASSERT_EQ(locked.reduced_chain().num_joints(), 6);
    ASSERT_EQ(locked.GetOutputPort("q_d").size(), 7);
    auto paper_context = paper.CreateDefaultContext();
    auto locked_context = locked.CreateDefaultContext();
    for (const double t : {0.0, 1.3, 4.1}) {
      FixPaperPathAt(paper, paper_context.get(), t);
      FixPaperPathAt(locked, locked_context.get(), t);
      for (const char* port : {"q_d", "qdot_d", "qddot_d", "qdddot_d"}) {
        VectorXd y6(6), y7(7);
        paper.GetOutputPort(port).Calc(*paper_context, y6);
        locked.GetOutputPort(port).Calc(*locked_context, y7);
        VectorXd expected(7);
        expected << y6.head(after + 1), 0.0, y6.tail(5 - after);
        EXPECT_LT((y7 - expected).cwiseAbs().maxCoeff(), 1e-12) << port << " at t = " << t;
      }
    }
  }
}

TEST(JointSpaceReferenceLockedTest, TheFullChainsKinematicsHoldAtTheOutputs) {
  // The extra joint locked at 0.4: the reduced chain is not the paper's arm, so the
  // numeric solver (the IK block's LM) serves it; the truth is the full 7-joint chain's FK
  // and J at q_d.
  const Chain full = PaperArmWithExtraJoint(2);
  JointSpaceReferenceOptions options;
  options.with_jerk = true;
  options.locked_joints = {{3, 0.4}};
  const Chain reduced = LockJoints(full, options.locked_joints);
  const trajectories::OperationalTrajectory path = trajectories::PaperTrajectory();
  Workspace<double> ws(full);
  // The reference, the solver's seed: the reduced chain's solution at the time evaluated
  // from the paper arm's q there (a one-off solve), so within the solver's seed distance.
  Eigen::Isometry3d pose_at = Eigen::Isometry3d::Identity();
  pose_at.linear() = path.Rotation(0.5);
  pose_at.translation() = path.Position(0.5);
  const auto lm = std::make_shared<LevenbergMarquardtIkSolver>(reduced);
  JointVectord q_start(6);
  std::string why;
  ASSERT_TRUE(lm->Solve(pose_at, paper_arm::MakeInverseKinematics().SolveOne(pose_at, 2).solutions[1], q_start, why))
      << why;
  JointVectord reference(7);
  reference << q_start.head(3), 0.0, q_start.tail(3);
  options.initial_reference = reference;
  const JointSpaceReference block("locked", full, lm, options);
  auto context = block.CreateDefaultContext();
  FixPaperPathAt(block, context.get(), 0.5);
  VectorXd q(7), qdot(7), qddot(7);
  block.GetOutputPort("q_d").Calc(*context, q);
  block.GetOutputPort("qdot_d").Calc(*context, qdot);
  block.GetOutputPort("qddot_d").Calc(*context, qddot);
  EXPECT_EQ(q[3], 0.4);
  EXPECT_EQ(qdot[3], 0.0);
  EXPECT_EQ(qddot[3], 0.0);
  const trajectories::TrajectorySample x = path.Evaluate(0.5);
  if (rled::testing::CountsMalloc()) {
    // With joints locked too, an evaluation at a new time allocates nothing.
    VectorXd y(7);
    rled::testing::ScopedAllocationCount allocations;
    for (int k = 1; k <= 5; ++k) {
      context->SetTime(0.5 + 1e-4 * k);
      for (int port = 0; port < 4; ++port) block.get_output_port(port).Calc(*context, y);
    }
    EXPECT_EQ(allocations.count(), 0u);
    context->SetTime(0.5);
  }
  const JointVectord q_full = q;
  const Eigen::Isometry3d pose = ToolPose(full, ws, q_full);
  EXPECT_LT((pose.translation() - x.position).norm(), 1e-8);
  EXPECT_LT((pose.linear() - x.rotation).cwiseAbs().maxCoeff(), 1e-8);
  // J q̇ = ẋ with the full chain's J (its locked column multiplies a zero rate).
  const Jacobiand J = ComputeJacobian(full, ws, q_full);
  EXPECT_LT((J * JointVectord(qdot) - x.twist).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, x.twist.norm()));
}

TEST(JointSpaceReferenceLockedTest, TheLockMustLeaveSixFreeJointsAndErrorsNameTheJoint) {
  const Chain seven = PaperArmWithExtraJoint(2);
  EXPECT_THAT([&] { JointSpaceReference("r", seven, paper_arm::MakeInverseKinematics()); },
              ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "JointSpaceReference 'r': chain 'paper arm \\+ 1' has 7 joints and 0 locked; J⁻¹ of docs/model.md "
                  "§1 needs 6 free joints: lock 1 \\(options\\(\\).locked_joints\\)")));
  JointSpaceReferenceOptions two;
  two.locked_joints = {{3, 0.0}, {0, 0.0}};
  EXPECT_THAT([&] { JointSpaceReference("r", seven, std::make_shared<FakeSolver>(5), two); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("has 7 joints and 2 locked; J⁻¹ of docs/model.md §1 needs 6 free joints")));
  JointSpaceReferenceOptions outside;
  outside.locked_joints = {{3, 2.0}};
  EXPECT_THAT([&] { JointSpaceReference("r", seven, std::make_shared<FakeSolver>(6), outside); },
              ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex(
                  "JointSpaceReference 'r': locked_joints: JointLock: joint 4 'extra' of chain 'paper arm \\+ 1': "
                  "the locked value 2 is outside the joint's limits \\[-1, 1\\]")));
  JointSpaceReferenceOptions one;
  one.locked_joints = {{3, 0.0}};
  one.initial_reference = Vector6d::Zero();
  EXPECT_THAT([&] { JointSpaceReference("r", seven, std::make_shared<FakeSolver>(6), one); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("JointSpaceReference 'r': initial_reference has 6 entries, the chain 7 joints")));
}

// The block with the numeric solver (LevenbergMarquardtIkSolver) on a 6-joint arm of no
// closed-form class (tests/diagrams/data/offset_wrist.urdf), along a tool path made from a
// known joint path q*(t): x_d = FK(q*), ẋ_d = J q̇*, ẍ_d = J q̈* + J̇ q̇*, so q_d = q* is the
// truth. The path swings joint 1 by ±0.9 rad, so the unwrap reference (the seed) moves.
class NumericJointSpaceReferenceTest : public ::testing::Test {
 protected:
  NumericJointSpaceReferenceTest()
      : chain_(parsers::LoadRobot(std::string(RLED_SOURCE_DIR) + "/tests/diagrams/data/offset_wrist.urdf",
                                  "base_link", "tool0")
                   .chain),
        solver_(std::make_shared<LevenbergMarquardtIkSolver>(chain_)),
        block_("ik", chain_, solver_, Options()),
        context_(block_.CreateDefaultContext()),
        ws_(chain_) {}

  static Vector6d QStar(double t, int derivative = 0) {
    static const Vector6d centre = (Vector6d() << 0.0, 0.4, 1.5, 0.2, 1.5, 0.0).finished();
    static const Vector6d amplitude = (Vector6d() << 0.9, 0.3, 0.4, 0.5, 0.3, 0.6).finished();
    static const Vector6d omega = (Vector6d() << 1.0, 1.3, 0.9, 1.7, 1.1, 2.0).finished();
    Vector6d q;
    for (int j = 0; j < 6; ++j) {
      const double phase = omega[j] * t + 0.3 * j;
      const double w = std::pow(omega[j], derivative);
      switch (derivative % 4) {
        case 0: q[j] = (derivative == 0 ? centre[j] : 0.0) + amplitude[j] * w * std::sin(phase); break;
        case 1: q[j] = amplitude[j] * w * std::cos(phase); break;
        case 2: q[j] = -amplitude[j] * w * std::sin(phase); break;
        default: q[j] = -amplitude[j] * w * std::cos(phase); break;
      }
    }
    return q;
  }
  static JointSpaceReferenceOptions Options() {
    JointSpaceReferenceOptions options;
    options.unwrap_period = 0.1;  // the scenarios' ik.unwrap_period_s
    options.initial_reference = QStar(0.0);
    return options;
  }
  // Fixes `context`'s inputs to the path at t and sets its time.
  void FixAt(Context* context, double t) {
    const Vector6d q = QStar(t), qd = QStar(t, 1), qdd = QStar(t, 2);
    const Jacobiand Jd = ComputeJacobianTimeDerivative(chain_, ws_, q, qd);
    const Jacobiand J = ws_.jacobian;
    const Eigen::Isometry3d pose = ws_.tool_frame.ToIsometry();
    const Eigen::Matrix3d R = pose.linear();
    context->SetTime(t);
    block_.GetInputPort("position").FixValue(context, pose.translation());
    block_.GetInputPort("rotation").FixValue(context, Eigen::Map<const VectorXd>(R.data(), 9));
    block_.GetInputPort("twist").FixValue(context, VectorXd(J * qd));
    block_.GetInputPort("acceleration").FixValue(context, VectorXd(J * qdd + Jd * qd));
  }
  VectorXd Out(const Context& context, const char* name) {
    VectorXd y(6);
    block_.GetOutputPort(name).Calc(context, y);
    return y;
  }
  void Update(Context* context) {
    VectorXd next = context->get_discrete_state();
    block_.CalcDiscreteUpdate(*context, next);
    context->SetDiscreteState(next);
  }

  Chain chain_;
  std::shared_ptr<const LevenbergMarquardtIkSolver> solver_;
  JointSpaceReference block_;
  std::unique_ptr<Context> context_;
  Workspace<double> ws_;
};

// q_d is q*(t) to 1e-10 rad with FK(q_d) the pose to 1e-10; q̇_d and q̈_d are the central
// differences of q_d and q̇_d (h = 1e-4 s; their error h²/6 · |q⃛| is below 1e-8), and
// the truth q̇*, q̈*. The reference moves (updates every 0.1 s) without moving q_d.
TEST_F(NumericJointSpaceReferenceTest, TracksTheGeneratingPathAndItsDerivatives) {
  EXPECT_THAT(block_.ik_solver().Describe(), ::testing::HasSubstr("Levenberg"));
  const double h = 1e-4;
  double worst_q = 0.0, worst_pose = 0.0, worst_qd = 0.0, worst_qdd = 0.0, worst_truth = 0.0;
  int moves = 0;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k;
    FixAt(context_.get(), t);
    const VectorXd reference = context_->get_discrete_state();
    Update(context_.get());
    if (context_->get_discrete_state() != reference) ++moves;
    const double te = t + 0.05;  // between two updates: the seed is less than r = 0.3 rad behind
    FixAt(context_.get(), te - h);
    const VectorXd q_minus = Out(*context_, "q_d"), qd_minus = Out(*context_, "qdot_d");
    FixAt(context_.get(), te + h);
    const VectorXd q_plus = Out(*context_, "q_d"), qd_plus = Out(*context_, "qdot_d");
    FixAt(context_.get(), te);
    const VectorXd q = Out(*context_, "q_d"), qd = Out(*context_, "qdot_d"), qdd = Out(*context_, "qddot_d");
    worst_q = std::max(worst_q, (q - VectorXd(QStar(te))).cwiseAbs().maxCoeff());
    const Eigen::Isometry3d pose = ToolPose(chain_, ws_, q);
    const Eigen::Isometry3d desired = ToolPose(chain_, ws_, QStar(te));
    worst_pose = std::max({worst_pose, (pose.translation() - desired.translation()).norm(),
                           (pose.linear() - desired.linear()).cwiseAbs().maxCoeff()});
    worst_qd = std::max(worst_qd, ((q_plus - q_minus) / (2 * h) - qd).cwiseAbs().maxCoeff());
    worst_qdd = std::max(worst_qdd, ((qd_plus - qd_minus) / (2 * h) - qdd).cwiseAbs().maxCoeff());
    worst_truth = std::max({worst_truth, (qd - VectorXd(QStar(te, 1))).cwiseAbs().maxCoeff(),
                            (qdd - VectorXd(QStar(te, 2))).cwiseAbs().maxCoeff()});
  }
  EXPECT_GE(moves, 3) << "the unwrap reference, the solver's seed, moved";
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_pose, 1e-10);
  EXPECT_LT(worst_qd, 1e-6);
  EXPECT_LT(worst_qdd, 1e-6);
  EXPECT_LT(worst_truth, 1e-9);
}

// The outputs are a function of (t, inputs, reference): evaluated at t2 then t1, or t1
// then t2, in another context, they are the same bits (both times within the solver's
// seed distance of the reference).
TEST_F(NumericJointSpaceReferenceTest, OutputsDoNotDependOnEvaluationOrderOrContext) {
  const double t1 = 0.25, t2 = 0.3;
  FixAt(context_.get(), t2);
  const VectorXd q2 = Out(*context_, "q_d"), qd2 = Out(*context_, "qdot_d"), qdd2 = Out(*context_, "qddot_d");
  FixAt(context_.get(), t1);
  const VectorXd q1 = Out(*context_, "q_d"), qd1 = Out(*context_, "qdot_d"), qdd1 = Out(*context_, "qddot_d");
  auto other = block_.CreateDefaultContext();
  FixAt(other.get(), t1);
  EXPECT_EQ(Out(*other, "q_d"), q1);
  EXPECT_EQ(Out(*other, "qdot_d"), qd1);
  EXPECT_EQ(Out(*other, "qddot_d"), qdd1);
  FixAt(other.get(), t2);
  EXPECT_EQ(Out(*other, "q_d"), q2);
  EXPECT_EQ(Out(*other, "qdot_d"), qd2);
  EXPECT_EQ(Out(*other, "qddot_d"), qdd2);
  EXPECT_GT((q1 - VectorXd(Options().initial_reference.value())).cwiseAbs().maxCoeff(), 0.2)
      << "the seed is away from q_d";
}

// Two contexts evaluated at once in two threads (each its own scratch) give the bits of
// one context evaluated alone: no scratch is shared between contexts.
TEST_F(NumericJointSpaceReferenceTest, ContextsInTwoThreadsShareNoScratch) {
  std::vector<double> times;
  for (int k = 0; k < 150; ++k) times.push_back(0.002 * k);  // q_d within 0.3 rad of the reference
  std::vector<VectorXd> alone;
  for (double t : times) {
    FixAt(context_.get(), t);
    alone.push_back(Out(*context_, "q_d"));
  }
  std::vector<std::unique_ptr<Context>> contexts;
  std::vector<std::vector<VectorXd>> results(2);
  for (int i = 0; i < 2; ++i) contexts.push_back(block_.CreateDefaultContext());
  // Each thread its own workspace for the inputs (FixAt's is the fixture's).
  auto run = [&](int i) {
    Workspace<double> ws(chain_);
    for (double t : times) {
      const Vector6d q = QStar(t), qd = QStar(t, 1), qdd = QStar(t, 2);
      const Jacobiand Jd = ComputeJacobianTimeDerivative(chain_, ws, q, qd);
      const Jacobiand J = ws.jacobian;
      const Eigen::Matrix3d R = ws.tool_frame.R;
      Context* c = contexts[static_cast<size_t>(i)].get();
      c->SetTime(t);
      block_.GetInputPort("position").FixValue(c, VectorXd(ws.tool_frame.p));
      block_.GetInputPort("rotation").FixValue(c, Eigen::Map<const VectorXd>(R.data(), 9));
      block_.GetInputPort("twist").FixValue(c, VectorXd(J * qd));
      block_.GetInputPort("acceleration").FixValue(c, VectorXd(J * qdd + Jd * qd));
      VectorXd y(6);
      block_.GetOutputPort("q_d").Calc(*c, y);
      results[static_cast<size_t>(i)].push_back(y);
    }
  };
  std::thread a(run, 0), b(run, 1);
  a.join();
  b.join();
  for (size_t k = 0; k < times.size(); ++k) {
    EXPECT_EQ(results[0][k], alone[k]) << "t = " << times[k];
    EXPECT_EQ(results[1][k], alone[k]) << "t = " << times[k];
  }
}

TEST_F(NumericJointSpaceReferenceTest, EvaluationsAllocateNothing) {
  if (!rled::testing::CountsMalloc()) GTEST_SKIP() << rled::testing::kMallocCountUnavailable;
  FixAt(context_.get(), 0.2);
  Out(*context_, "q_d");
  VectorXd y(6);
  rled::testing::ScopedAllocationCount allocations;
  for (int k = 0; k < 10; ++k) {
    context_->SetTime(0.2 + 1e-4 * k);  // a new key: solves again
    for (int port = 0; port < 4; ++port) block_.get_output_port(port).Calc(*context_, y);
  }
  EXPECT_EQ(allocations.count(), 0u);
}

// q*(0.5) has joint 1 at 0.43 rad from the reference q*(0), beyond the LM solver's seed
// distance (0.3 rad): the evaluation fails rather than serve a solution that may be
// another IK branch, naming the joint, q_d and the seed; the same state at an update is
// the update's error, naming the period.
TEST_F(NumericJointSpaceReferenceTest, ASolutionBeyondTheSeedDistanceIsAnError) {
  EXPECT_EQ(solver_->max_seed_offset(), 0.3);
  FixAt(context_.get(), 0.5);
  const double q1 = QStar(0.5)[0];
  ASSERT_GT(q1 - QStar(0.0)[0], 0.3);
  EXPECT_THAT([&] { Out(*context_, "q_d"); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(
                  "JointSpaceReference 'ik' at t = 0.5 s: the numeric IK reached a solution 0.4314[0-9]* rad from its"
                  " seed at joint 1 \\(q_d = 0.4314[0-9]* rad, seed = unwrap reference = 0 rad\\), beyond the 0.3 rad"
                  " its solver \\(numeric \\(Levenberg–Marquardt from the seed\\)\\) handles: another IK branch, or"
                  " a path faster than the unwrap period of 0.1 s allows: shorten unwrap_period \\(a scenario's"
                  " ik.unwrap_period_s\\)")));
  EXPECT_NEAR(q1, 0.431483, 1e-6);
  EXPECT_THAT([&] { Update(context_.get()); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(
                  "JointSpaceReference 'ik' at t = 0.5 s: joint 1 of q_d is 0.4314[0-9]* rad from its unwrap reference"
                  " after one unwrap period of 0.1 s, beyond the 0.3 rad its IK solver \\(numeric"
                  " \\(Levenberg–Marquardt from the seed\\)\\) handles from its seed \\(a joint may move by less than 0.15 rad"
                  " within one period\\): shorten unwrap_period \\(a scenario's ik.unwrap_period_s\\)")));
  // Within the distance, the update moves the reference once a joint is r/2 = 0.15 rad
  // from it, and not before.
  FixAt(context_.get(), 0.1);  // joint 1 at 0.090 rad, the others nearer
  ASSERT_LT((QStar(0.1) - QStar(0.0)).cwiseAbs().maxCoeff(), 0.15);
  const VectorXd held = context_->get_discrete_state();
  Update(context_.get());
  EXPECT_EQ(context_->get_discrete_state(), held);
  FixAt(context_.get(), 0.2);  // joint 1 at 0.179 rad
  ASSERT_GT((QStar(0.2) - QStar(0.0)).cwiseAbs().maxCoeff(), 0.15);
  const VectorXd q = Out(*context_, "q_d");
  Update(context_.get());
  EXPECT_EQ(context_->get_discrete_state().tail(6), q);
  EXPECT_EQ(Out(*context_, "q_d"), q);
}

// A solver that declares a seed distance and answers another IK branch, 0.4 rad from the
// seed at joint 3 (the elbow): the block fails at once, naming the joint and both values.
class OtherBranchSolver final : public IkSolver {
 public:
  explicit OtherBranchSolver(double seed_distance = 0.25) : seed_distance_(seed_distance) {}
  int num_joints() const override { return 6; }
  std::string Describe() const override { return "other branch"; }
  double max_seed_offset() const override { return seed_distance_; }

 protected:
  bool DoSolve(const Eigen::Isometry3d&, const JointVectord& seed, Scratch*, JointVectord& q,
               std::string&) const override {
    q = seed;
    q[2] += 0.4;
    return true;
  }

 private:
  double seed_distance_;
};

TEST(JointSpaceReferenceSolverTest, ASolutionOnAnotherBranchIsAnErrorNamingTheJointAndBothValues) {
  JointSpaceReferenceOptions options;
  options.initial_reference = Vector6d::Constant(0.5);
  const JointSpaceReference block("numeric", paper_arm::MakeChain(), std::make_shared<OtherBranchSolver>(), options);
  auto context = block.CreateDefaultContext();
  FixPaperPathAt(block, context.get(), 1.25);
  VectorXd q(6);
  EXPECT_THAT([&] { block.GetOutputPort("q_d").Calc(*context, q); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(
                  "JointSpaceReference 'numeric' at t = 1.25 s: the numeric IK reached a solution 0.4 rad from its seed"
                  " at joint 3 \\(q_d = 0.9 rad, seed = unwrap reference = 0.5 rad\\), beyond the 0.25 rad its solver"
                  " \\(other branch\\) handles: another IK branch, .*")));
  // With caching disabled the check holds too: no evaluation serves the solution.
  context->DisableCaching();
  EXPECT_THROW(block.GetOutputPort("qdot_d").Calc(*context, q), SimulationError);
  // A solver must declare a positive distance.
  EXPECT_THAT([&] { JointSpaceReference("zero", paper_arm::MakeChain(), std::make_shared<OtherBranchSolver>(0.0)); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr(
                  "JointSpaceReference 'zero': the IK solver (other branch) declares a seed distance (max_seed_offset)"
                  " that is not positive")));
}

// On a locked chain the message numbers the joint in the full chain: the solver's joint 3 is
// the arm's joint 4 with a joint locked before it.
TEST(JointSpaceReferenceSolverTest, ASolutionOnAnotherBranchOfALockedChainNamesTheFullChainsJoint) {
  JointSpaceReferenceOptions options;
  options.locked_joints = {{1, 0.0}};
  JointVectord reference = JointVectord::Constant(7, 0.5);
  reference[1] = 0.0;
  options.initial_reference = reference;
  const JointSpaceReference block("numeric", PaperArmWithExtraJoint(0), std::make_shared<OtherBranchSolver>(),
                                  options);
  auto context = block.CreateDefaultContext();
  FixPaperPathAt(block, context.get(), 1.25);
  VectorXd q(7);
  EXPECT_THAT([&] { block.GetOutputPort("q_d").Calc(*context, q); },
              ::testing::ThrowsMessage<SimulationError>(::testing::HasSubstr(
                  "the numeric IK reached a solution 0.4 rad from its seed at joint 4 (q_d = 0.9 rad")));
}

// An unreachable pose: a SimulationError naming the block, the time and the LM status.
TEST_F(NumericJointSpaceReferenceTest, AnUnreachablePoseNamesTheBlockTheTimeAndTheStatus) {
  FixAt(context_.get(), 0.3);
  block_.GetInputPort("position").FixValue(context_.get(), Eigen::Vector3d(2.5, 0.0, 0.4));
  EXPECT_THAT([&] { Out(*context_, "q_d"); },
              ::testing::ThrowsMessage<SimulationError>(MatchesRegex(
                  "JointSpaceReference 'ik' at t = 0.3 s: the numeric IK \\(Levenberg–Marquardt from the seed\\)"
                  " did not converge: (local minimum of the pose error|maximum iterations|held at a joint limit):"
                  " position error [0-9.]+ m, .*")));
}

}  // namespace
}  // namespace rled::manipulator
