// The `tuning:` section of scenario files: what it reads, and its errors (file:line: key).
#include "rled/diagrams/tuning/tuning_spec.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/diagrams/scenario_yaml.h"
#include "rled/diagrams/tuning/evaluator.h"

namespace rled::tuning {
namespace {

using ::testing::MatchesRegex;

std::string ErrorOf(const std::string& text) {
  try {
    const TuningProblem p = ParseTuningYaml(text, "t.yaml");
    Evaluator evaluator(p.scenario, p.spec);  // checks the keys against the scenario
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(name: mine
duration_s: 1
steady_from_s: 0.5
tuning:
  parameters:
    controller.lambda: {min: 2, max: 40}
    controller.phi: {min: 1.0e-3, max: 1, log: true}
  cost:
    ise_joint: 1
    voltage_effort: 0.5
  constraints:
    peak_voltage: false
    reaching_time_max_s: 0.8
  robust:
    aggregate: worst
    plants:
      - name: weak
        scale: {motors.R: 1.2}
        set: {disturbances.w_R.noise.seed: 3}
  algorithm:
    global: GN_ISRES
    local: LN_COBYLA
    searches: 3
  budget:
    max_evaluations: 40
    max_time_s: 10
  seed: 7
)";

TEST(TuningSpecTest, ReadsEverySection) {
  const TuningProblem p = ParseTuningYaml(kGood, "t.yaml");
  EXPECT_EQ(p.scenario.name, "mine");
  EXPECT_EQ(p.scenario.duration_s, 1.0);
  ASSERT_EQ(p.spec.parameters.size(), 2u);
  EXPECT_EQ(p.spec.parameters[0].key, "controller.lambda");
  EXPECT_FALSE(p.spec.parameters[0].log_scale);
  EXPECT_EQ(p.spec.parameters[1].key, "controller.phi");
  EXPECT_TRUE(p.spec.parameters[1].log_scale);
  EXPECT_EQ(p.spec.parameters[1].min, 1e-3);
  ASSERT_EQ(p.spec.cost.size(), 2u);
  EXPECT_EQ(p.spec.cost[1].name, "voltage_effort");
  EXPECT_EQ(p.spec.cost[1].weight, 0.5);
  EXPECT_FALSE(p.spec.constraints.peak_voltage);
  EXPECT_EQ(p.spec.constraints.reaching_time_max_s, 0.8);
  EXPECT_FALSE(p.spec.constraints.steady_e_inf_max_rad.has_value());
  EXPECT_EQ(p.spec.robust.aggregate, RobustAggregate::kWorst);
  ASSERT_EQ(p.spec.robust.plants.size(), 1u);
  EXPECT_EQ(p.spec.robust.plants[0].scale[0].first, "motors.R");
  EXPECT_EQ(p.spec.robust.plants[0].set[0].second, "3");
  EXPECT_EQ(p.spec.algorithm.global, "GN_ISRES");
  EXPECT_EQ(p.spec.algorithm.local, "LN_COBYLA");
  EXPECT_EQ(p.spec.algorithm.searches, 3);
  EXPECT_EQ(p.spec.budget.max_evaluations, 40);
  EXPECT_EQ(p.spec.budget.max_time_s, 10.0);
  EXPECT_EQ(p.spec.seed, 7u);
}

TEST(TuningSpecTest, SpecRoundTripsThroughYaml) {
  const TuningProblem p = ParseTuningYaml(kGood, "t.yaml");
  const TuningProblem q = ParseTuningYaml("duration_s: 1\nsteady_from_s: 0.5\n" + TuningSpecToYaml(p.spec), "u.yaml");
  EXPECT_EQ(TuningSpecToYaml(p.spec), TuningSpecToYaml(q.spec));
}

TEST(TuningSpecTest, WithoutSectionGivesTheDefault) {
  const TuningProblem p = ParseTuningYaml("duration_s: 4\n", "t.yaml");
  EXPECT_EQ(TuningSpecToYaml(p.spec), TuningSpecToYaml(DefaultTuningSpec()));
}

TEST(TuningSpecTest, ShippedExamplesParse) {
  for (const char* file : {"paper_tune.yaml", "paper_tune_robust.yaml", "paper_tune_1khz.yaml", "paper_tune_10khz.yaml",
                           "paper_tune_1khz_clipped.yaml", "short_tune.yaml"}) {
    SCOPED_TRACE(file);
    const TuningProblem p = LoadTuningFile(std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/" + file);
    EXPECT_NO_THROW(Evaluator(p.scenario, p.spec));
  }
}

// A scenario naming its robot and motors files by relative paths reads as a tuning file
// from any working directory: the files are found beside it, as LoadScenarioFile finds them.
TEST(TuningSpecTest, ArmScenariosFindTheirRobotFilesBesideThem) {
  for (const char* file : {"diagrams/scenarios/ur5.yaml", "diagrams/scenarios/panda.yaml", "tests/diagrams/data/myarm.yaml"}) {
    SCOPED_TRACE(file);
    const std::string path = std::string(RLED_SOURCE_DIR) + "/" + file;
    const TuningProblem p = LoadTuningFile(path);
    EXPECT_EQ(diagrams::ScenarioToYaml(p.scenario), diagrams::ScenarioToYaml(diagrams::LoadScenarioFile(path)));
    EXPECT_TRUE(std::filesystem::path(p.scenario.robot.file).is_absolute()) << p.scenario.robot.file;
    EXPECT_NO_THROW(Evaluator(p.scenario, p.spec));
  }
  // Parsed from text, the directory is the caller's; none given, the working directory
  // (the test's is the build tree, which has no myarm.urdf).
  const std::string data = std::string(RLED_SOURCE_DIR) + "/tests/diagrams/data";
  const std::string text =
      "robot: {file: myarm.urdf, base: base_link, tip: tool0}\nmotors: {file: myarm_motors.yaml}\n"
      "trajectory: {kind: joint, via: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0]], durations: [1]}\n";
  EXPECT_EQ(ParseTuningYaml(text, "t.yaml", data).scenario.robot.file, data + "/myarm.urdf");
  try {
    ParseTuningYaml(text, "t.yaml");
    ADD_FAILURE() << "myarm.urdf found in the working directory";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), MatchesRegex("t\\.yaml:1: robot\\.file 'myarm\\.urdf': myarm\\.urdf: cannot open the file.*"));
  }
}

TEST(TuningSpecTest, RobustPlantsPerturbThePlantFactorsAndKeepTheModel) {
  const TuningProblem p = LoadTuningFile(std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/paper_tune_robust.yaml");
  ASSERT_GE(p.spec.robust.plants.size(), 3u);
  const diagrams::Scenario heavy = ApplyPlant(p.scenario, p.spec.robust.plants[1]);
  EXPECT_EQ(heavy.plant.link_mass_scale, Eigen::VectorXd::Constant(6, 1.2));
  EXPECT_EQ(heavy.plant.motor_R_scale, Eigen::VectorXd::Constant(6, 1.2));
  EXPECT_EQ(heavy.plant.motor_K_t_scale, Eigen::VectorXd::Constant(6, 0.8));
  // The controller's model: the scenario's motors, unchanged.
  EXPECT_EQ(heavy.motors.R, p.scenario.motors.R);
  EXPECT_EQ(heavy.motors.K_t, p.scenario.motors.K_t);
}

TEST(TuningSpecTest, PlainScenarioFilesStillRejectTheSection) {
  EXPECT_THROW(diagrams::ParseScenarioYaml("tuning: {}\n", "s.yaml"), std::invalid_argument);
}

TEST(TuningSpecTest, InvertedBounds) {
  EXPECT_THAT(ErrorOf("tuning:\n  parameters:\n    controller.phi: {min: 1, max: 0.1}\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.parameters\.controller\.phi: min must be below max .*got min 1, max 0\.1)"));
}

TEST(TuningSpecTest, LogScaleNeedsPositiveBounds) {
  EXPECT_THAT(ErrorOf("tuning:\n  parameters:\n    controller.gamma: {min: 0, max: 10, log: true}\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.parameters\.controller\.gamma: a log-scaled parameter needs min > 0.*)"));
}

TEST(TuningSpecTest, InfeasibleBoundForTheScenario) {
  // Φ must be positive in any scenario: a bound of -1 can never be simulated.
  EXPECT_THAT(ErrorOf("tuning:\n  parameters:\n    controller.phi: {min: -1, max: 1}\n"),
              MatchesRegex(R"(tuning\.parameters\.controller\.phi: infeasible bound min = -1: controller\.phi: must be positive.*)"));
}

TEST(TuningSpecTest, UnknownParameterListsTheKnownOnes) {
  EXPECT_THAT(ErrorOf("tuning:\n  parameters:\n    controller.lamda: {min: 1, max: 2}\n"),
              MatchesRegex(R"(tuning\.parameters\.controller\.lamda: unknown parameter \(numeric keys: .*motors\.R\[0\.\.5\].*controller\.lambda, .*)"));
}

TEST(TuningSpecTest, UnknownAlgorithm) {
  EXPECT_THAT(ErrorOf("tuning:\n  algorithm:\n    global: GN_FOO\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.algorithm\.global: must be one of GN_DIRECT_L, GN_ISRES, GN_MLSL, GN_MLSL_LDS, none, got 'GN_FOO')"));
  EXPECT_THAT(ErrorOf("tuning:\n  algorithm:\n    local: LN_NEWTON\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.algorithm\.local: must be one of LN_BOBYQA, .*got 'LN_NEWTON')"));
}

TEST(TuningSpecTest, UnknownCostTermAndKey) {
  EXPECT_THAT(ErrorOf("tuning:\n  cost:\n    ise: 1\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.cost\.ise: unknown cost term \(known: ise_joint, .*\))"));
  EXPECT_THAT(ErrorOf("tuning:\n  budgett: {}\n"),
              MatchesRegex(R"(t\.yaml:2: tuning\.budgett: unknown key \(known here: parameters, .*\))"));
}

TEST(TuningSpecTest, BadRobustPlantKey) {
  EXPECT_THAT(ErrorOf("tuning:\n  robust:\n    plants:\n      - name: x\n        scale: {motors.Q: 1.2}\n"),
              MatchesRegex(R"(tuning\.robust\.plants\[0\] \('x'\): motors\.Q: unknown key.*)"));
}

TEST(TuningSpecTest, LoaderAndValidatorGiveTheSameRule) {
  // One description of the section: a value refused in a file (with its line) is refused
  // in code with the same words.
  EXPECT_THAT(ErrorOf("tuning:\n  budget:\n    max_evaluations: 1\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.budget\.max_evaluations: must be at least 2, got 1)"));
  TuningSpec spec = DefaultTuningSpec();
  spec.budget.max_evaluations = 1;
  EXPECT_THAT([&] { ValidateTuningSpec(spec); }, ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex(
                                                     R"(tuning\.budget\.max_evaluations: must be at least 2, got 1)")));
  EXPECT_THAT(ErrorOf("tuning:\n  algorithm:\n    global_fraction: 1.5\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.algorithm\.global_fraction: must be in \(0, 1\], got 1\.5)"));
  spec = DefaultTuningSpec();
  spec.algorithm.global_fraction = 1.5;
  EXPECT_THAT([&] { ValidateTuningSpec(spec); }, ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex(
                                                     R"(tuning\.algorithm\.global_fraction: must be in \(0, 1\], got 1\.5)")));
  EXPECT_THAT(ErrorOf("tuning:\n  seed: -1\n"), MatchesRegex(R"(t\.yaml:2: tuning\.seed: must be >= 0, got -1)"));
  EXPECT_THAT(ErrorOf("tuning:\n  constraints:\n    reaching_time_max_s: 0\n"),
              MatchesRegex(R"(t\.yaml:3: tuning\.constraints\.reaching_time_max_s: must be positive \(or none\), got 0)"));
}

TEST(TuningSpecTest, WriterQuotesWhatYamlWouldReadOtherwise) {
  TuningSpec spec = DefaultTuningSpec();
  spec.robust.plants.push_back({"heavy \"arm\": # 1.2", {{"plant.link_mass_scale", 1.2}},
                                {{"disturbances.w_R.noise.rms", "[0.5, 0.5, 0.5, 0.2, 0.2, 0.2]"},
                                 {"disturbances.w_R.noise.enabled", "true"}}});
  const TuningProblem back = ParseTuningYaml("duration_s: 1\n" + TuningSpecToYaml(spec), "w.yaml");
  ASSERT_EQ(back.spec.robust.plants.size(), 1u);
  EXPECT_EQ(back.spec.robust.plants[0].name, spec.robust.plants[0].name);
  EXPECT_EQ(back.spec.robust.plants[0].scale, spec.robust.plants[0].scale);
  EXPECT_EQ(back.spec.robust.plants[0].set, spec.robust.plants[0].set);
  EXPECT_EQ(TuningSpecToYaml(back.spec), TuningSpecToYaml(spec));
}

TEST(TuningSpecTest, ValidateCatchesSpecsMadeInCode) {
  TuningSpec spec = DefaultTuningSpec();
  spec.parameters[0].min = 200;  // above max = 100
  EXPECT_THROW(ValidateTuningSpec(spec), std::invalid_argument);
  spec = DefaultTuningSpec();
  spec.algorithm.global = "GN_MLSL";
  spec.algorithm.local = "none";
  EXPECT_THAT([&] { ValidateTuningSpec(spec); },
              ::testing::ThrowsMessage<std::invalid_argument>(MatchesRegex(".*GN_MLSL needs a local method.*")));
}

}  // namespace
}  // namespace rled::tuning
