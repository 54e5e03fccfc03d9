// Every shipped arm's scenario (diagrams/scenarios/<arm>.yaml, docs/robots.md), and an arm
// of a user's own (a URDF and a motors file that nothing else uses), runs from its file
// under the paper's controller and meets the paper's claims for it: the sliding
// variables reach the boundary layer ‖s‖∞ ≤ Φ and stay in it, the steady joint error is
// within the bound Φ/λ² that the layer implies (docs/model.md §3), and no motor needs more
// than its V_max.

#include <algorithm>
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/diagrams/reference_diagram.h"
#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/scenario_yaml.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/ik_solver.h"
#include "rled/systems/manipulator/jacobian.h"
#include "rled/systems/manipulator/joint_lock.h"
#include "rled/systems/manipulator/operational_space.h"
#include "rled/systems/manipulator/workspace.h"

namespace rled::diagrams {
namespace {

// A shipped scenario by name, or a path under the source tree (the worked example of
// docs/robots.md, tests/diagrams/data/myarm.yaml: a URDF no other file has).
Scenario Shipped(const std::string& name) {
  const std::string root = std::string(RLED_SOURCE_DIR) + "/";
  if (name.find('/') != std::string::npos) return LoadScenarioFile(root + name);
  return LoadScenarioFile(root + "diagrams/scenarios/" + name + ".yaml");
}

class ArmScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ArmScenarioTest, ReachesTheLayerStaysInItAndUnderVmax) {
  const Scenario scenario = Shipped(GetParam());
  EXPECT_NE(scenario.robot.file, "") << "an arm scenario names its robot file";
  const ScenarioSummary s = RunScenario(scenario).summary;
  EXPECT_EQ(s.simulated_time_s, scenario.duration_s);
  EXPECT_LT(s.reaching_time_s, 0.5);
  EXPECT_LE(s.max_s_inf_after_reaching, s.phi);
  EXPECT_LT(s.max_e_inf_steady_rad, s.e_bound_rad);
  ASSERT_EQ(s.peak_voltage_V.size(), s.voltage_limit_V.size());
  for (Eigen::Index j = 0; j < s.peak_voltage_V.size(); ++j) {
    EXPECT_LT(s.peak_voltage_V[j], s.voltage_limit_V[j]) << "joint " << j + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, ArmScenarioTest,
                         ::testing::Values("paper_urdf", "puma560", "kr6r700", "ur5", "panda",
                                           "panda_operational", "tests/diagrams/data/myarm.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param.find('/') == std::string::npos ? info.param : std::string("myarm");
                         });

// The paper's arm from its URDF and motors file is the built-in model to 1e-12 (M, g, FK;
// robot_files_test), and its IK (OPW from the chain) the geometric one to 1e-12: the two runs
// differ only by the integrator's error control reacting to last-bit differences, so by
// about its tolerance (rtol 1e-6), not more.
TEST(ArmScenarioTest, ThePaperArmFromFilesRunsAsTheBuiltInModel) {
  const VectorLog files = RunScenario(Shipped("paper_urdf")).timeseries;
  const VectorLog built_in = RunScenario(PaperScenario()).timeseries;
  ASSERT_EQ(files.num_samples(), built_in.num_samples());
  const int q = built_in.ColumnIndex("q_1");
  ASSERT_EQ(files.ColumnIndex("q_1"), q);
  double worst = 0.0;
  for (int k = 0; k < files.num_samples(); ++k) {
    worst = std::max(worst, (files.sample(k).segment<6>(q) - built_in.sample(k).segment<6>(q)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 5e-6);
  EXPECT_GT(worst, 0.0) << "the two runs take different code paths (OPW against the geometric IK)";
}

// The redundant arm on an operational path (ik.lock: panda_joint3): the locked joint's q_d
// is its value at every sample, and q_d is the path through the full 7-joint arm: its FK
// (the URDF's chain, not the IK's reduced one) at q_d(t) is p_d(t) to the IK's tolerance.
TEST(ArmScenarioTest, ThePandaOperationalPathHoldsJoint3AndQdIsThePathThroughTheFullArm) {
  const Scenario scenario = Shipped("panda_operational");
  const VectorLog log = RunScenario(scenario).timeseries;
  const manipulator::Chain arm = MakeRobot(scenario);
  ASSERT_EQ(arm.num_joints(), 7);
  manipulator::Workspace<double> ws(arm);
  const int q_d = log.ColumnIndex("q_d_1"), p_d = log.ColumnIndex("p_d_x");
  ASSERT_GE(log.num_samples(), 8000);
  double worst = 0.0, moved = 0.0;
  for (int k = 0; k < log.num_samples(); ++k) {
    const manipulator::JointVectord q = log.sample(k).segment<7>(q_d);
    ASSERT_EQ(q[2], 0.0) << "sample " << k;
    moved = std::max(moved, (q - log.sample(0).segment<7>(q_d)).cwiseAbs().maxCoeff());
    const Eigen::Isometry3d pose = manipulator::ToolPose(arm, ws, q);
    worst = std::max(worst, (pose.translation() - log.sample(k).segment<3>(p_d)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 0.1) << "the other joints follow the path";
}

// Why panda_operational.yaml locks joint 3 (docs/robots.md, "Redundant arms"): along its path,
// tracked by the IK block's solver from the ready posture, the reduced chain's J is better
// conditioned with joint 3 locked (at 0) than with joint 7 (at π/4), both reaching every pose.
TEST(ArmScenarioTest, PandaPathIsBetterConditionedWithJoint3Locked) {
  const Scenario scenario = Shipped("panda_operational");
  const manipulator::Chain arm = MakeRobot(scenario);
  const trajectories::OperationalTrajectory path = MakeTrajectory(scenario);
  const manipulator::JointVectord ready = *scenario.initial.q;
  auto worst_condition = [&](int locked) {
    const manipulator::JointLock lock(arm, {{locked, ready[locked]}});
    const manipulator::LevenbergMarquardtIkSolver ik(lock.reduced_chain());
    manipulator::Workspace<double> ws(lock.reduced_chain());
    manipulator::JointVectord q = lock.Reduce(ready), next = q;
    double worst = 0.0;
    for (double t = path.start_time(); t <= path.end_time(); t += 0.01) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = path.Rotation(t);
      pose.translation() = path.Position(t);
      std::string why;
      EXPECT_TRUE(ik.Solve(pose, q, next, why)) << "joint " << locked + 1 << " locked, t = " << t << ": " << why;
      q = next;
      const manipulator::Matrix6d J = manipulator::ComputeJacobian(lock.reduced_chain(), ws, q);
      worst = std::max(worst, manipulator::JacobianConditionNumber(J));
    }
    return worst;
  };
  const double joint3 = worst_condition(2), joint7 = worst_condition(6);
  EXPECT_LT(joint3, 10.0);
  EXPECT_GT(joint7, 2.0 * joint3);
}

}  // namespace
}  // namespace rled::diagrams
