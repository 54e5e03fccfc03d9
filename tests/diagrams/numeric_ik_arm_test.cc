// A 6-joint arm of no closed-form class (tests/diagrams/data/offset_wrist.urdf: its wrist is
// not spherical and axes 2, 3, 4 are not parallel) tracks an operational path under the
// paper's controller through the numeric IK (LevenbergMarquardtIkSolver): the sliding
// variables reach the boundary layer ‖s‖∞ ≤ Φ and stay in it, the steady joint error is
// within Φ/λ² (docs/model.md §3), the tool follows the path, and no motor needs more than
// its V_max.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/diagrams/ik_factory.h"
#include "rled/diagrams/robot.h"
#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/scenario_yaml.h"

namespace rled::diagrams {
namespace {

TEST(NumericIkArmTest, AnArmWithoutAClosedFormTracksAnOperationalPath) {
  const Scenario scenario =
      LoadScenarioFile(std::string(RLED_SOURCE_DIR) + "/tests/diagrams/data/offset_wrist.yaml");
  const manipulator::Chain chain = MakeRobot(scenario.robot);
  EXPECT_THAT(MakeIkSolver(scenario, chain)->Describe(), ::testing::HasSubstr("Levenberg–Marquardt"));
  const ScenarioSummary s = RunScenario(scenario).summary;
  EXPECT_EQ(s.simulated_time_s, scenario.duration_s);
  EXPECT_LT(s.reaching_time_s, 0.5);
  EXPECT_LE(s.max_s_inf_after_reaching, s.phi);
  EXPECT_LT(s.max_e_inf_steady_rad, s.e_bound_rad);
  // The tool within 0.1 mm of the path: the joint error bound Φ/λ² = 1e-4 rad times the
  // arm's reach (under 1 m).
  EXPECT_LT(s.max_position_error_steady_mm, 0.1);
  ASSERT_EQ(s.peak_voltage_V.size(), s.voltage_limit_V.size());
  for (Eigen::Index j = 0; j < s.peak_voltage_V.size(); ++j) {
    EXPECT_LT(s.peak_voltage_V[j], s.voltage_limit_V[j]) << "joint " << j + 1;
  }
}

}  // namespace
}  // namespace rled::diagrams
