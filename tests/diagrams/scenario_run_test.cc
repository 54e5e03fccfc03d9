#include "rled/diagrams/scenario_run.h"

#include <chrono>
#include <cmath>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rled::diagrams {
namespace {

int Column(const VectorLog& log, const std::string& name) {
  const auto& names = log.column_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::out_of_range("no column " + name);
  return static_cast<int>(it - names.begin());
}

void PrintSummary(const ScenarioSummary& s) {
  std::printf("reaching %.4f s, max|s| after %.3g, beta_hat %.6g (change after reaching %.3g)\n", s.reaching_time_s,
              s.max_s_inf_after_reaching, s.beta_hat_final, s.beta_hat_change_after_reaching);
  std::printf("steady: e_inf %.3g rad (bound %.3g), position %.3g mm, axes %.3g %.3g %.3g\n", s.max_e_inf_steady_rad,
              s.e_bound_rad, s.max_position_error_steady_mm, s.max_orientation_error_steady[0],
              s.max_orientation_error_steady[1], s.max_orientation_error_steady[2]);
  std::printf("peak V: %.3g %.3g %.3g %.3g %.3g %.3g; chattering %.4g V/s\n", s.peak_voltage_V[0], s.peak_voltage_V[1],
              s.peak_voltage_V[2], s.peak_voltage_V[3], s.peak_voltage_V[4], s.peak_voltage_V[5], s.chattering_index);
  std::printf("%s: %ld steps, %ld rejected, %ld f evals, %ld updates, wall %.3f s\n", s.statistics.integrator.c_str(),
              s.statistics.steps, s.statistics.rejected_steps, s.statistics.derivative_evaluations,
              s.statistics.discrete_updates, s.statistics.wall_time_s);
}

TEST(ScenarioRunTest, ShortPaperRunIsFiniteAndSlidingVariableDecreases) {
  Scenario s = PaperScenario();
  s.duration_s = 0.5;
  s.steady_from_s = 0.4;
  int progress_calls = 0;
  RunOptions options;
  options.progress = [&](double t, double duration) {
    EXPECT_LE(t, duration);
    ++progress_calls;
  };
  const ScenarioResult result = RunScenario(s, options);
  PrintSummary(result.summary);
  const VectorLog& log = result.timeseries;
  ASSERT_GE(log.num_samples(), 500);
  EXPECT_TRUE(log.data().allFinite());
  EXPECT_GT(progress_calls, 5);
  const int s_inf = Column(log, "s_inf");
  const double s_start = log.data().row(s_inf).head(10).maxCoeff();
  const double s_end = log.data().row(s_inf).tail(50).maxCoeff();
  EXPECT_GT(s_start, 1.0);
  EXPECT_LT(s_end, 0.1 * s_start);
  EXPECT_GT(result.summary.beta_hat_final, 0.0);
}

// The paper's claims (MODEL.md §3–4) on the full 8 s reference run.
TEST(ScenarioRunTest, FullPaperRunReproducesThePapersClaims) {
  const Scenario s = PaperScenario();
  const ScenarioResult result = RunScenario(s);
  const ScenarioSummary& m = result.summary;
  PrintSummary(m);
  EXPECT_TRUE(result.timeseries.data().allFinite());
  // ‖s‖∞ ≤ Φ from early on and staying (the paper: about 1 s; the prototype: 0.3 s).
  ASSERT_TRUE(std::isfinite(m.reaching_time_s));
  EXPECT_LT(m.reaching_time_s, 1.5);
  EXPECT_LE(m.max_s_inf_after_reaching, s.controller.phi);
  // ‖e‖∞ ≤ Φ/λ² = 1e-4 rad in the steady window.
  EXPECT_LE(m.max_e_inf_steady_rad, m.e_bound_rad);
  // β̂ constant after reaching (52).
  EXPECT_GT(m.beta_hat_final, 1e4);
  EXPECT_EQ(m.beta_hat_change_after_reaching, 0.0);
  // End-effector errors of the order the paper reports (0.01 mm, 4e-4).
  EXPECT_LT(m.max_position_error_steady_mm, 0.1);
  EXPECT_LT(m.max_orientation_error_steady.maxCoeff(), 2e-3);
  // Voltages under V_max in the reference run.
  for (int j = 0; j < 6; ++j) EXPECT_LT(m.peak_voltage_V[j], m.voltage_limit_V[j]) << "joint " << j + 1;
}

TEST(ScenarioRunTest, LiteralBackEmfModelDivergesWithAnErrorNamingTimeAndJoint) {
  Scenario s = PaperScenario();
  s.controller.model = controllers::ControllerModel::kBackEmfLiteral;
  s.duration_s = 1.5;
  s.steady_from_s = 1.0;
  try {
    RunScenario(s);
    FAIL() << "the literal f^3 run should diverge (MODEL.md §4)";
  } catch (const ScenarioRunError& e) {
    std::printf("%s\n", e.what());
    EXPECT_THAT(e.what(), ::testing::MatchesRegex(".*t = [0-9.]+ s.*joint [1-6].*|.*joint [1-6].*t = [0-9.]+ s.*"));
    EXPECT_GT(e.time(), 0.2);
    EXPECT_LT(e.time(), 1.0);
    const VectorLog& partial = e.partial_result().timeseries;
    EXPECT_GT(partial.num_samples(), 100);
    EXPECT_TRUE(partial.data().allFinite());
  }
}

TEST(ScenarioRunTest, RunsAreIndependentAcrossThreads) {
  Scenario s = PaperScenario();
  s.duration_s = 0.2;
  s.steady_from_s = 0.1;
  ScenarioResult a, b;
  std::thread first([&] { a = RunScenario(s); });
  std::thread second([&] { b = RunScenario(s); });
  first.join();
  second.join();
  const ScenarioResult alone = RunScenario(s);
  EXPECT_EQ(a.timeseries.data(), alone.timeseries.data());
  EXPECT_EQ(b.timeseries.data(), alone.timeseries.data());
}

}  // namespace
}  // namespace rled::diagrams
