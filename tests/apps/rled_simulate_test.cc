// `rled simulate` and `rled diagram` end to end: the built binary, as a user runs it.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rled/framework/primitives/vector_log.h"
#include "rled/tests/apps/command_runner.h"

namespace {

namespace fs = std::filesystem;

using rled::testing::TempDir;

// Runs `arguments` through the shell; returns the exit status and fills `output` with
// stdout and stderr.
int RunRled(const std::string& arguments, std::string* output) {
  return rled::testing::RunCommand(std::string(RLED_BINARY) + " " + arguments, output);
}

void WriteFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

TEST(RledSimulateTest, ShortPaperRunWritesCsvJsonAndFigures) {
  const fs::path dir = TempDir("simulate_ok");
  std::string output;
  ASSERT_EQ(RunRled("simulate --duration 0.6 --out " + dir.string(), &output), 0) << output;
  EXPECT_THAT(output, ::testing::HasSubstr("reaching time"));
  const rled::VectorLog log = rled::VectorLog::ReadCsv((dir / "timeseries.csv").string());
  EXPECT_GE(log.num_samples(), 600);
  EXPECT_TRUE(log.data().allFinite());
  for (const char* column : {"q_1", "q_d_6", "e_3", "s_2", "beta_hat", "v_4", "i_5", "position_error_mm",
                             "x_axis_error", "z_axis_error"}) {
    EXPECT_THAT(log.column_names(), ::testing::Contains(column));
  }
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  for (const char* key : {"reaching_time_s", "max_s_inf_after_reaching", "beta_hat_final",
                          "beta_hat_change_after_reaching", "max_e_inf_steady_rad", "max_position_error_steady_mm",
                          "max_orientation_error_steady", "peak_voltage_V", "voltage_limit_V", "chattering_index",
                          "wall_time_s", "realtime_factor", "integrator"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["integrator"]["name"], "cvode-bdf");
  EXPECT_EQ(summary["peak_voltage_V"].size(), 6u);
  EXPECT_TRUE(summary["ok"].get<bool>());
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* png : {"joint_errors.png", "position_error.png", "orientation_errors.png",
                            "sliding_variables.png", "beta_hat.png", "voltages.png", "path_3d.png"}) {
      EXPECT_TRUE(fs::exists(dir / png) && fs::file_size(dir / png) > 1000) << png;
    }
  }
  EXPECT_TRUE(fs::exists(dir / "scenario.yaml"));
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.tmp"));
}

TEST(RledSimulateTest, FailingRunLeavesItsPartialCsvAndExitsNonZero) {
  const fs::path dir = TempDir("simulate_fail");
  WriteFile(dir / "literal.yaml", "name: literal\ncontroller:\n  model: back-emf-literal\nduration_s: 1.5\n"
                                  "steady_from_s: 1\n");
  std::string output;
  const int status = RunRled("simulate " + (dir / "literal.yaml").string() + " --no-figures --out " + (dir / "out").string(),
                         &output);
  EXPECT_NE(status, 0) << output;
  EXPECT_THAT(output, ::testing::MatchesRegex("(.|\n)*error: the simulation failed at t = [0-9.]+ s: .*joint [1-6](.|\n)*"));
  const rled::VectorLog log = rled::VectorLog::ReadCsv((dir / "out" / "timeseries.csv").string());
  EXPECT_GT(log.num_samples(), 100);
  EXPECT_LT(log.times().back(), 1.0);
  EXPECT_TRUE(log.data().allFinite());
}

TEST(RledSimulateTest, BadScenarioFileIsAnErrorWithFileLineAndKey) {
  const fs::path dir = TempDir("simulate_bad");
  WriteFile(dir / "bad.yaml", "name: bad\ncontroller:\n  phi: -1\n");
  std::string output;
  EXPECT_NE(RunRled("simulate " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string(), &output), 0);
  EXPECT_THAT(output, ::testing::HasSubstr("bad.yaml:3: controller.phi: must be positive, got -1"));
}

TEST(RledSimulateTest, BaselineControllerScenarioRunsAndIsSavedAsRun) {
  const fs::path dir = TempDir("simulate_pid");
  WriteFile(dir / "pid.yaml", "name: pid\ncontroller:\n  type: pid\n  pid:\n    kd: [3, 3, 3, 3, 3, 3]\n");
  std::string output;
  ASSERT_EQ(RunRled("simulate " + (dir / "pid.yaml").string() + " --duration 0.3 --no-figures --out " +
                        (dir / "out").string(),
                    &output),
            0)
      << output;
  std::ifstream saved(dir / "out" / "scenario.yaml");
  std::stringstream text;
  text << saved.rdbuf();
  EXPECT_THAT(text.str(), ::testing::HasSubstr("type: pid"));
  EXPECT_THAT(text.str(), ::testing::HasSubstr("kd: [3, 3, 3, 3, 3, 3]"));
  std::ifstream json_file(dir / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  EXPECT_TRUE(summary["ok"].get<bool>());
  EXPECT_EQ(summary["beta_hat_final"].get<double>(), 0.0);
}

// --no-caching recomputes every cache and memo and --check-dependencies checks every
// block's reads: neither changes a number of the timeseries.
TEST(RledSimulateTest, NoCachingAndDependencyCheckingGiveTheSameTimeseries) {
  const fs::path dir = TempDir("simulate_ab");
  std::string output;
  for (const char* flags : {"", " --no-caching", " --check-dependencies"}) {
    const std::string out = (dir / (std::string("out") + (flags[0] ? flags + 3 : ""))).string();
    ASSERT_EQ(RunRled(std::string("simulate --duration 0.5 --no-figures --quiet") + flags + " --out " + out, &output),
              0)
        << output;
  }
  const rled::VectorLog a = rled::VectorLog::ReadCsv((dir / "out" / "timeseries.csv").string());
  const rled::VectorLog b = rled::VectorLog::ReadCsv((dir / "outno-caching" / "timeseries.csv").string());
  const rled::VectorLog c = rled::VectorLog::ReadCsv((dir / "outcheck-dependencies" / "timeseries.csv").string());
  ASSERT_EQ(a.num_samples(), b.num_samples());
  ASSERT_EQ(a.num_samples(), c.num_samples());
  EXPECT_GT(a.num_samples(), 400);
  EXPECT_EQ((a.data() - b.data()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.data() - c.data()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(RledSimulateTest, AFileThatOnlyShortensTheRunRunsAsDurationDoes) {
  // The paper's steady window starts at 3 s: a file with duration_s: 0.4 alone moves it
  // to 0.2 s as --duration 0.4 does, instead of failing on steady_from_s.
  const fs::path dir = TempDir("simulate_short");
  WriteFile(dir / "short.yaml", "duration_s: 0.4\n");
  std::string from_file, from_option;
  ASSERT_EQ(RunRled("simulate " + (dir / "short.yaml").string() + " --print-scenario", &from_file), 0) << from_file;
  ASSERT_EQ(RunRled("simulate --duration 0.4 --print-scenario", &from_option), 0) << from_option;
  EXPECT_THAT(from_file, ::testing::HasSubstr("\nduration_s: 0.4\n"));
  EXPECT_THAT(from_file, ::testing::HasSubstr("\nsteady_from_s: 0.2\n"));
  EXPECT_EQ(from_file, from_option);
}

TEST(RledDiagramTest, PrintsTheReferenceDiagramAsGraphviz) {
  std::string output;
  ASSERT_EQ(RunRled("diagram", &output), 0) << output;
  EXPECT_THAT(output, ::testing::HasSubstr("digraph"));
  for (const char* name : {"trajectory", "inverse_kinematics", "controller", "motors", "arm", "logger"}) {
    EXPECT_THAT(output, ::testing::HasSubstr(name));
  }
}

// The shipped joint-space scenario: the paper's arm with no IK block, reaching the layer.
TEST(RledSimulateTest, ShippedJointSpaceScenarioRunsWithoutIk) {
  const fs::path dir = TempDir("simulate_joint");
  std::string output;
  const std::string scenario = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/paper_joint.yaml";
  ASSERT_EQ(RunRled("simulate " + scenario + " --duration 1 --no-figures --quiet --out " + dir.string(), &output), 0)
      << output;
  const rled::VectorLog log = rled::VectorLog::ReadCsv((dir / "timeseries.csv").string());
  ASSERT_EQ(log.column_names().size(), 7u * 6 + 13);
  // q_d(0) is the first via point.
  EXPECT_EQ(log.sample(0)[1 * 6], -0.32);
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  ASSERT_TRUE(summary["reaching_time_s"].is_number()) << summary.dump();
  EXPECT_LT(summary["reaching_time_s"].get<double>(), 0.5);
  std::string dot;
  ASSERT_EQ(RunRled("diagram " + scenario, &dot), 0) << dot;
  EXPECT_THAT(dot, ::testing::HasSubstr("desired_tool_pose"));
  EXPECT_THAT(dot, ::testing::Not(::testing::HasSubstr("inverse_kinematics")));
}

// The shipped redundant arm on an operational path (ik.lock): a run of the file writes the
// seven figures and a summary of its 7 joints.
TEST(RledSimulateTest, ShippedRedundantArmOperationalScenarioWritesFiguresAndSummary) {
  const fs::path dir = TempDir("simulate_panda_operational");
  std::string output;
  const std::string scenario = std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/panda_operational.yaml";
  ASSERT_EQ(RunRled("simulate " + scenario + " --duration 1 --quiet --out " + dir.string(), &output), 0) << output;
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  EXPECT_TRUE(summary["ok"].get<bool>());
  EXPECT_EQ(summary["peak_voltage_V"].size(), 7u);
  ASSERT_TRUE(summary["reaching_time_s"].is_number()) << summary.dump();
  EXPECT_LT(summary["reaching_time_s"].get<double>(), 0.5);
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    for (const char* png : {"joint_errors.png", "position_error.png", "orientation_errors.png",
                            "sliding_variables.png", "beta_hat.png", "voltages.png", "path_3d.png"}) {
      EXPECT_TRUE(fs::exists(dir / png) && fs::file_size(dir / png) > 1000) << png;
    }
  }
}

}  // namespace

