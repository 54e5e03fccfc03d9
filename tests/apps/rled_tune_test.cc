// `rled tune` end to end: the built binary on the short tuning scenario and on every
// shipped arm's scenario.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/scenario_yaml.h"
#include "rled/diagrams/tuning/cost.h"
#include "rled/diagrams/tuning/tuning_spec.h"
#include "rled/framework/primitives/vector_log.h"
#include "rled/tests/apps/command_runner.h"

namespace {

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

using rled::testing::RunCommand;
using rled::testing::TempDir;

std::string ShortTune() { return std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/short_tune.yaml"; }

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The history.csv row of evaluation `n` (1-based; 0: the header) as fields.
std::vector<std::string> Row(const std::string& csv, int n) {
  std::istringstream in(csv);
  std::string line;
  for (int i = 0; i <= n && std::getline(in, line); ++i) {
  }
  std::vector<std::string> fields;
  std::istringstream fields_in(line);
  std::string f;
  while (std::getline(fields_in, f, ',')) fields.push_back(f);
  return fields;
}

// The index of history.csv's column `name`.
std::size_t Column(const std::string& csv, const std::string& name) {
  const std::vector<std::string> header = Row(csv, 0);
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("history.csv has no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

// What `rled tune` printed: "rled tune: scenario 'NAME', N evaluations (REASON), ...",
// "  start: cost C", "  best:  cost C at evaluation K: key = value ...".
struct TuneRun {
  std::string output;
  std::string scenario_name, stop_reason;
  int evaluations = 0, best_evaluation = 0;
  double start_cost = 0.0, best_cost = 0.0;
  bool best_feasible = false;
  std::vector<std::pair<std::string, double>> best;  // the printed gains, in spec order
};

// Runs `rled tune SCENARIO --out DIR ARGUMENTS --quiet` (exit status 0 asserted).
TuneRun Tune(const std::string& scenario, const fs::path& dir, const std::string& arguments) {
  TuneRun run;
  const int status = RunCommand(std::string(RLED_BINARY) + " tune " + scenario + " --out " + dir.string() + " " +
                                    arguments + " --quiet",
                                &run.output);
  EXPECT_EQ(status, 0) << run.output;
  std::smatch m;
  const std::regex summary("rled tune: scenario '([^']*)', ([0-9]+) evaluations \\(([a-z]+)\\)");
  if (std::regex_search(run.output, m, summary)) {
    run.scenario_name = m[1];
    run.evaluations = std::stoi(m[2]);
    run.stop_reason = m[3];
  }
  if (std::regex_search(run.output, m, std::regex("\n  start: cost ([^ \n]+)"))) run.start_cost = std::stod(m[1]);
  const std::regex best("\n  best:  cost ([^ \n]+)( \\(infeasible\\))? at evaluation ([0-9]+):([^\n]*)");
  if (std::regex_search(run.output, m, best)) {
    run.best_cost = std::stod(m[1]);
    run.best_feasible = !m[2].matched;
    run.best_evaluation = std::stoi(m[3]);
    const std::string gains = m[4];
    const std::regex pair(" ([^ =]+) = ([^ ]+)");
    for (auto it = std::sregex_iterator(gains.begin(), gains.end(), pair); it != std::sregex_iterator(); ++it) {
      run.best.emplace_back((*it)[1], std::stod((*it)[2]));
    }
  }
  EXPECT_FALSE(run.scenario_name.empty()) << "no summary line in\n" << run.output;
  return run;
}

// `rled simulate DIR/best.yaml`, its timeseries.csv reduced by the spec's cost: what the
// tuner's evaluation of those gains must have been.
double CostOfSimulating(const fs::path& dir, const rled::tuning::TuningSpec& spec) {
  const fs::path sim = dir / "sim";
  std::string out;
  EXPECT_EQ(RunCommand(std::string(RLED_BINARY) + " simulate " + (dir / "best.yaml").string() + " --out " +
                           sim.string() + " --no-figures --quiet",
                       &out),
            0)
      << out;
  const rled::diagrams::Scenario tuned = rled::diagrams::LoadScenarioFile((dir / "best.yaml").string());
  rled::diagrams::ScenarioResult result;
  result.timeseries = rled::VectorLog::ReadCsv((sim / "timeseries.csv").string());
  result.summary = rled::diagrams::Summarize(tuned, result.timeseries);
  return rled::tuning::ComputeCost(spec, tuned, result).cost;
}

TEST(RledTuneTest, WritesEveryFileAndBestYamlSimulatesToTheReportedCost) {
  const fs::path dir = TempDir("tune_short");
  const TuneRun run = Tune(ShortTune(), dir, "--threads 2 --max-evals 15");
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*rled tune: scenario 'short', 15 evaluations(.|\n)*best:  cost (.|\n)*"));
  for (const char* f : {"history.csv", "best.yaml", "report.md", "convergence.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_THAT(entry.path().string(), ::testing::Not(HasSubstr(".tmp"))) << "a temporary file was left behind";
  }
  const std::string history = ReadFile(dir / "history.csv");
  EXPECT_THAT(history, MatchesRegex("evaluation,phase,search,step,controller.lambda,controller.phi,controller.gamma,"
                                    "cost,penalized_cost,ise_joint,g_peak_voltage,g_steady_e_inf,feasible,failed,"
                                    "wall_time_s,failure\n1,start,-1,0,10,0.01,10000,(.|\n)*"));
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), 16);
  const std::string report = ReadFile(dir / "report.md");
  EXPECT_THAT(report, HasSubstr("| reaching time (s) |"));
  EXPECT_THAT(report, HasSubstr("| peak |v_6| (V), V_max 24 |"));

  // The best row's cost, against `rled simulate best.yaml` reduced by the same cost.
  const double reported = std::stod(Row(history, run.best_evaluation)[Column(history, "cost")]);
  const double again = CostOfSimulating(dir, rled::tuning::LoadTuningFile(ShortTune()).spec);
  EXPECT_NEAR(again, reported, 1e-9 * reported);
}

// Every shipped arm (docs/robots.md, "The shipped arms"), and the worked example of a
// user's own arm, tuned from its scenario file as it stands: the file has no tuning
// section, so the spec is DefaultTuningSpec() (λ, Φ, γ; cost ise_joint; peak voltage), on
// a small budget. The commands and their results are docs/robots.md's "Tuned gains" table.
// A case is a path under the source tree; its name is the file's stem.
class RledTuneArmTest : public ::testing::TestWithParam<std::string> {};

constexpr int kArmBudget = 24;

TEST_P(RledTuneArmTest, BeatsThePaperGainsWithinTheBoundsAndBestYamlReproducesTheCost) {
  const std::string path = std::string(RLED_SOURCE_DIR) + "/" + GetParam();
  const rled::tuning::TuningProblem problem = rled::tuning::LoadTuningFile(path);
  const rled::tuning::TuningSpec& spec = problem.spec;
  const int n = static_cast<int>(problem.scenario.motors.R.size());  // one motor per joint
  const fs::path dir = TempDir("tune_arm_" + fs::path(path).stem().string());
  const TuneRun run =
      Tune(path, dir, "--threads 2 --searches 2 --no-figures --max-evals " + std::to_string(kArmBudget));
  EXPECT_EQ(run.scenario_name, problem.scenario.name);
  ASSERT_GT(run.best_evaluation, 0) << run.output;

  // The stop as reported: the whole budget, or a local phase converged early (docs/tuning.md).
  if (run.stop_reason == "budget") {
    EXPECT_EQ(run.evaluations, kArmBudget);
  } else {
    EXPECT_EQ(run.stop_reason, "converged");
    EXPECT_LE(run.evaluations, kArmBudget);
  }
  const std::string history = ReadFile(dir / "history.csv");
  EXPECT_EQ(std::count(history.begin(), history.end(), '\n'), run.evaluations + 1);

  // The start is the scenario's own gains (the paper's); the best is the feasible
  // evaluation of lowest cost, and these arms' paper gains are not their best. The
  // printed costs have 6 digits, history.csv's every digit.
  const std::size_t cost = Column(history, "cost"), feasible = Column(history, "feasible");
  ASSERT_EQ(Row(history, 1)[Column(history, "phase")], "start");
  const double start = std::stod(Row(history, 1)[cost]);
  const double best = std::stod(Row(history, run.best_evaluation)[cost]);
  EXPECT_NEAR(run.start_cost, start, 5e-6 * start);
  EXPECT_NEAR(run.best_cost, best, 5e-6 * best);
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= run.evaluations; ++k) {
    const std::vector<std::string> row = Row(history, k);
    if (row[feasible] == "1") lowest = std::min(lowest, std::stod(row[cost]));
  }
  EXPECT_TRUE(run.best_feasible);
  EXPECT_EQ(best, lowest);
  EXPECT_LT(best, start);

  // The printed gains are best.yaml's, each within its bounds.
  const rled::diagrams::Scenario tuned = rled::diagrams::LoadScenarioFile((dir / "best.yaml").string());
  ASSERT_EQ(run.best.size(), spec.parameters.size()) << run.output;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const rled::tuning::TunedParameter& p = spec.parameters[i];
    const double value = rled::diagrams::GetScenarioNumber(tuned, p.key);
    EXPECT_EQ(run.best[i].first, p.key);
    EXPECT_NEAR(run.best[i].second, value, 1e-5 * std::abs(value)) << p.key;  // printed with 6 digits
    EXPECT_GE(value, p.min) << p.key;
    EXPECT_LE(value, p.max) << p.key;
  }

  // The report has a row per joint of this arm, and no more.
  const std::string report = ReadFile(dir / "report.md");
  EXPECT_THAT(report, ContainsRegex("\\| peak \\|v_" + std::to_string(n) + "\\| \\(V\\), V_max [0-9.e+]+ \\|"));
  EXPECT_THAT(report, Not(HasSubstr("|v_" + std::to_string(n + 1) + "|")));

  // best.yaml, written away from the scenario, finds the robot files and simulates to the
  // reported cost (the runs are the same computation: docs/tuning.md).
  EXPECT_NEAR(CostOfSimulating(dir, spec), best, 1e-9 * best);
}

INSTANTIATE_TEST_SUITE_P(Arms, RledTuneArmTest,
                         ::testing::Values("diagrams/scenarios/paper_urdf.yaml", "diagrams/scenarios/puma560.yaml",
                                           "diagrams/scenarios/kr6r700.yaml", "diagrams/scenarios/ur5.yaml",
                                           "diagrams/scenarios/panda.yaml", "diagrams/scenarios/panda_operational.yaml",
                                           "tests/diagrams/data/myarm.yaml", "tests/diagrams/data/offset_wrist.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return fs::path(info.param).stem().string();
                         });

TEST(RledTuneTest, BadInputFailsBeforeAnySimulation) {
  const fs::path dir = TempDir("tune_bad");
  struct Case {
    std::string file_text, arguments, message;
  };
  const std::vector<Case> cases = {
      {"tuning:\n  parameters:\n    controller.phi: {min: 1, max: 0.01}\n", "",
       R"(rled tune: error: bad\.yaml:3: tuning\.parameters\.controller\.phi: min must be below max.*)"},
      {"tuning:\n  parameters:\n    controller.lamda: {min: 1, max: 20}\n    controller.phi: {min: 0.001, max: 1}\n", "",
       R"(rled tune: error: tuning\.parameters\.controller\.lamda: unknown parameter \(numeric keys: .*controller\.lambda.*)"},
      {"tuning:\n  parameters:\n    controller.gamma: {min: -5, max: 10}\n    controller.phi: {min: 0.001, max: 1}\n", "",
       R"(rled tune: error: tuning\.parameters\.controller\.gamma: infeasible bound min = -5: controller\.gamma: must be >= 0.*)"},
      {"duration_s: 1\nsteady_from_s: 0.5\n", "--algorithm GN_FOO",
       R"(rled tune: error: tuning\.algorithm\.global: must be one of GN_DIRECT_L, GN_ISRES, GN_MLSL, GN_MLSL_LDS, none, got 'GN_FOO')"},
      {"duration_s: 1\nsteady_from_s: 0.5\n", "--algorithm NELDERMEAD", R"(rled tune: error: --algorithm: unknown algorithm 'NELDERMEAD'.*)"},
      {"duration_s: 1\nsteady_from_s: 0.5\n", "--local LN_NEWTON",
       R"(rled tune: error: tuning\.algorithm\.local: must be one of LN_BOBYQA, LN_COBYLA, LN_SBPLX, none, got 'LN_NEWTON')"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file_text + c.arguments);
    std::ofstream(dir / "bad.yaml") << c.file_text;
    std::string out;
    EXPECT_EQ(RunCommand(std::string(RLED_BINARY) + " tune " + (dir / "bad.yaml").string() + " --out " +
                      (dir / "out").string() + " " + c.arguments,
                  &out),
              2);
    EXPECT_THAT(out, MatchesRegex(c.message + "\n"));
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written for bad input";
  }
}

TEST(RledTuneTest, SigintStopsCleanlyAndWritesTheBestSoFar) {
  const fs::path dir = TempDir("tune_sigint");
  std::string out;
  // 1,000 evaluations would take minutes: SIGINT after 3 s.
  const int status = RunCommand("timeout --preserve-status -s INT 3 " + std::string(RLED_BINARY) + " tune " + ShortTune() + " --out " +
                             dir.string() + " --max-evals 1000 --threads 2 --quiet --no-figures",
                         &out);
  EXPECT_EQ(status, 130) << out;
  EXPECT_THAT(out, HasSubstr("(interrupted)"));
  EXPECT_TRUE(fs::exists(dir / "best.yaml"));
  EXPECT_TRUE(fs::exists(dir / "report.md"));
  const std::string history = ReadFile(dir / "history.csv");
  const long rows = std::count(history.begin(), history.end(), '\n') - 1;
  EXPECT_GE(rows, 2);
  EXPECT_LT(rows, 1000);
  EXPECT_NO_THROW(rled::diagrams::LoadScenarioFile((dir / "best.yaml").string()));
}

}  // namespace
