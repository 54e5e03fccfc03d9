// The tuner: on an analytic problem (a fake backend, fast and with a known optimum) and on
// the short scenario (diagrams/scenarios/short_tune.yaml), with real simulations.
#include "rled/diagrams/tuning/tuner.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/diagrams/scenario_run.h"
#include "rled/diagrams/scenario_yaml.h"
#include "rled/diagrams/tuning/cost.h"
#include "rled/diagrams/tuning/tuning_output.h"

namespace rled::tuning {
namespace {

// cost = (λ − 4)² + (log10 γ − 2)², constraint λ ≥ 5 (g = (5 − λ)/5); fails for λ > 9.
// The constrained optimum: λ = 5, γ = 100, cost 1.
class AnalyticBackend final : public EvaluationBackend {
 public:
  explicit AnalyticBackend(double penalty) : penalty_(penalty) {}
  EvaluationResult Evaluate(const std::vector<double>& x) const override {
    EvaluationResult r;
    r.parameters = x;
    if (x[0] > 9.0) {
      r.failed = true;
      r.failure = "diverged (made up)";
      r.cost = r.penalized_cost = 1e6;
      r.terms = {NAN};
      r.constraints = {1.0};
      return r;
    }
    r.cost = std::pow(x[0] - 4.0, 2) + std::pow(std::log10(x[1]) - 2.0, 2);
    r.terms = {r.cost};
    r.constraints = {(5.0 - x[0]) / 5.0};
    r.feasible = r.constraints[0] <= 0;
    r.penalized_cost = r.cost + penalty_ * std::max(0.0, r.constraints[0]);
    return r;
  }

 private:
  double penalty_;
};

TuningSpec AnalyticSpec(const std::string& global, const std::string& local) {
  TuningSpec spec = DefaultTuningSpec();
  spec.parameters = {{"controller.lambda", 1.0, 10.0, false}, {"controller.gamma", 1.0, 1e4, true}};
  spec.algorithm.global = global;
  spec.algorithm.local = local;
  spec.algorithm.searches = 3;
  spec.algorithm.local_xtol = 1e-6;
  spec.budget.max_evaluations = 301;
  return spec;
}

struct AlgorithmCase {
  const char* global;
  const char* local;
};

class AnalyticTest : public ::testing::TestWithParam<AlgorithmCase> {};

TEST_P(AnalyticTest, FindsTheConstrainedOptimum) {
  const TuningSpec spec = AnalyticSpec(GetParam().global, GetParam().local);
  const ParameterSpace space(spec.parameters, diagrams::PaperScenario());
  const AnalyticBackend backend(spec.penalty_weight);
  TunerOptions options;
  options.threads = 2;
  const TuningOutcome out = RunTuning(space, spec, {10.0, 1e4}, backend, options);
  EXPECT_LE(static_cast<int>(out.history.size()), spec.budget.max_evaluations);
  EXPECT_EQ(out.history.front().phase, "start");
  EXPECT_TRUE(out.history.front().result.failed);  // λ = 10 fails: logged, and the run went on
  const EvaluationResult& best = out.best_entry().result;
  EXPECT_TRUE(best.feasible);
  EXPECT_NEAR(best.parameters[0], 5.0, 0.05);
  EXPECT_NEAR(std::log10(best.parameters[1]), 2.0, 0.05);
  EXPECT_NEAR(best.cost, 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, AnalyticTest,
                         ::testing::Values(AlgorithmCase{"GN_DIRECT_L", "LN_BOBYQA"},
                                           AlgorithmCase{"GN_DIRECT_L", "LN_COBYLA"},
                                           AlgorithmCase{"GN_ISRES", "LN_SBPLX"},
                                           AlgorithmCase{"GN_MLSL_LDS", "LN_BOBYQA"},
                                           AlgorithmCase{"none", "LN_COBYLA"}));

TEST(TunerTest, SameSeedSameHistoryForAnyNumberOfThreads) {
  TuningSpec spec = AnalyticSpec("GN_ISRES", "LN_SBPLX");  // ISRES is random: the seed matters
  spec.algorithm.searches = 5;
  spec.budget.max_evaluations = 120;
  const ParameterSpace space(spec.parameters, diagrams::PaperScenario());
  const AnalyticBackend backend(spec.penalty_weight);
  TunerOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const std::string a = HistoryCsvWithoutTiming(RunTuning(space, spec, {3.0, 10.0}, backend, one), spec);
  const std::string b = HistoryCsvWithoutTiming(RunTuning(space, spec, {3.0, 10.0}, backend, three), spec);
  EXPECT_EQ(a, b);
  spec.seed = 2;
  const std::string c = HistoryCsvWithoutTiming(RunTuning(space, spec, {3.0, 10.0}, backend, three), spec);
  EXPECT_NE(a, c);
}

TEST(TunerTest, BudgetsAddUpToTheEvaluationBudget) {
  TuningSpec spec = AnalyticSpec("GN_DIRECT_L", "LN_BOBYQA");
  spec.budget.max_evaluations = 50;
  spec.algorithm.searches = 4;
  int total = 1;
  for (const auto& [g, l] : SearchBudgets(spec)) {
    EXPECT_GE(g, 1);
    EXPECT_GE(l, 1);
    total += g + l;
  }
  EXPECT_EQ(total, 50);
}

TEST(TunerTest, StopFlagEndsTheRunWithTheBestSoFar) {
  const TuningSpec spec = AnalyticSpec("GN_DIRECT_L", "LN_BOBYQA");
  const ParameterSpace space(spec.parameters, diagrams::PaperScenario());
  const AnalyticBackend backend(spec.penalty_weight);
  std::atomic<bool> stop{false};
  TunerOptions options;
  options.threads = 2;
  options.stop = &stop;
  options.progress = [&](const TuningProgress& p) {
    if (p.evaluations >= 20) stop = true;
  };
  const TuningOutcome out = RunTuning(space, spec, {3.0, 10.0}, backend, options);
  EXPECT_EQ(out.stop_reason, "interrupted");
  EXPECT_LT(out.history.size(), 30u);
  EXPECT_GE(out.best, 0);
}

// ---- real simulations: the short scenario ------------------------------------------

TuningProblem ShortProblem() {
  return LoadTuningFile(std::string(RLED_SOURCE_DIR) + "/diagrams/scenarios/short_tune.yaml");
}

TEST(TunerScenarioTest, ImprovesTheCostAndMeetsTheConstraints) {
  const TuningProblem p = ShortProblem();
  const Evaluator evaluator(p.scenario, p.spec);
  TunerOptions options;
  options.threads = 2;
  const TuningOutcome out =
      RunTuning(evaluator.space(), p.spec, evaluator.space().ValuesIn(p.scenario), evaluator, options);
  const EvaluationResult& start = out.start_entry().result;
  const EvaluationResult& best = out.best_entry().result;
  EXPECT_EQ(static_cast<int>(out.history.size()), p.spec.budget.max_evaluations);
  EXPECT_FALSE(start.failed) << start.failure;
  EXPECT_TRUE(best.feasible);
  for (double g : best.constraints) EXPECT_LE(g, 0.0);
  EXPECT_LT(best.cost, 0.5 * start.cost) << "start " << start.cost << ", best " << best.cost;

  // best.yaml re-simulates to the reported cost.
  const std::filesystem::path dir = std::filesystem::path(std::getenv("RLED_TEST_TMPDIR") ? std::getenv("RLED_TEST_TMPDIR") : "/tmp");
  const std::string path = (dir / "tuner_test_best.yaml").string();
  diagrams::SaveScenarioFile(evaluator.ScenarioFor(best.parameters), path);
  const diagrams::Scenario reloaded = diagrams::LoadScenarioFile(path);
  const CostValues again = ComputeCost(p.spec, reloaded, diagrams::RunScenario(reloaded));
  EXPECT_NEAR(again.cost, best.cost, 1e-12 * best.cost);
}

TEST(TunerScenarioTest, SameSeedSameHistoryWithRealRuns) {
  TuningProblem p = ShortProblem();
  p.spec.algorithm.global = "GN_ISRES";
  p.spec.budget.max_evaluations = 9;
  const Evaluator evaluator(p.scenario, p.spec);
  const std::vector<double> start = evaluator.space().ValuesIn(p.scenario);
  TunerOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const std::string a = HistoryCsvWithoutTiming(RunTuning(evaluator.space(), p.spec, start, evaluator, one), p.spec);
  const std::string b = HistoryCsvWithoutTiming(RunTuning(evaluator.space(), p.spec, start, evaluator, two), p.spec);
  EXPECT_EQ(a, b);
}

TEST(TunerScenarioTest, FailedSimulationCostsThePenaltyWithItsReason) {
  TuningProblem p = ShortProblem();
  p.scenario.integrator = "euler";  // explicit Euler with a 20 ms step on a 1 ms electrical time constant
  p.spec.parameters = {{"integrator.step_size", 1e-4, 2e-2, true}, {"controller.phi", 1e-3, 1, true}};
  const Evaluator evaluator(p.scenario, p.spec);
  const EvaluationResult r = evaluator.Evaluate({2e-2, 0.01});
  EXPECT_TRUE(r.failed);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.cost, p.spec.failure_cost);
  EXPECT_THAT(r.failure, ::testing::MatchesRegex(".*(NaN|infinite|speed|diverg).*"));
}

}  // namespace
}  // namespace rled::tuning
