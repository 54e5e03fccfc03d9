#include "rled/framework/integrators/dormand_prince54_integrator.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/error.h"
#include "rled/framework/simulator.h"
#include "rled/tests/support/allocation_counter.h"
#include "test_systems.h"

namespace rled {
namespace {

using ::testing::ContainsRegex;

double Extra(const Integrator& integrator, const std::string& name) {
  for (const auto& [key, value] : integrator.get_statistics().extra) {
    if (key == name) return value;
  }
  ADD_FAILURE() << "no statistic " << name;
  return std::nan("");
}

void RunTo(Integrator& integrator, const Context& context, double t_final) {
  while (context.get_time() < t_final) integrator.Step(t_final);
}

TEST(DormandPrince54IntegratorTest, NameAndKind) {
  DormandPrince54Integrator dopri;
  EXPECT_EQ(dopri.name(), "dopri54");
  EXPECT_TRUE(dopri.is_error_controlled());
  EXPECT_EQ(dopri.options().relative_tolerance, 1e-6);
  EXPECT_EQ(dopri.options().absolute_tolerance, 1e-9);
}

// The global error over two periods of an oscillator stays within a small multiple
// of the tolerance across six decades, and the work grows like tol^(−1/5).
TEST(DormandPrince54IntegratorTest, MeetsToleranceOnKnownSolution) {
  test::HarmonicOscillator system(1.0);
  const double t_final = 4.0 * M_PI;
  long previous_steps = 0;
  for (const double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    auto context = system.CreateDefaultContext();
    DormandPrince54Integrator dopri({.relative_tolerance = tol, .absolute_tolerance = tol});
    dopri.Initialize(system, context.get());
    RunTo(dopri, *context, t_final);
    ASSERT_EQ(context->get_time(), t_final);
    const double error = (context->get_continuous_state() - system.Exact(t_final)).norm();
    EXPECT_LE(error, 10.0 * tol) << "tol " << tol;
    const long steps = dopri.get_statistics().steps;
    EXPECT_GT(steps, previous_steps) << "tol " << tol;
    previous_steps = steps;
  }
}

TEST(DormandPrince54IntegratorTest, ExponentialDecayRelativeError) {
  test::Decay system(3.0, 1.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri({.relative_tolerance = 1e-8, .absolute_tolerance = 1e-14});
  dopri.Initialize(system, context.get());
  RunTo(dopri, *context, 5.0);
  const double exact = std::exp(-15.0);
  EXPECT_LE(std::abs(context->get_continuous_state()[0] - exact) / exact, 1e-7);
}

// Six evaluations per attempted step (FSAL), plus the first stage and the
// starting-step probe.
TEST(DormandPrince54IntegratorTest, FirstSameAsLastCountsSixEvaluationsPerStep) {
  test::HarmonicOscillator system(1.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  RunTo(dopri, *context, 10.0);
  const auto& stats = dopri.get_statistics();
  EXPECT_GT(stats.steps, 10);
  EXPECT_EQ(stats.derivative_evaluations, 6 * (stats.steps + stats.rejected_steps) + 2);
}

TEST(DormandPrince54IntegratorTest, ResetDiscardsTheSavedDerivative) {
  test::HarmonicOscillator system(1.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri({.initial_step = 0.01});  // no probe
  dopri.Initialize(system, context.get());
  dopri.Step(10.0);
  EXPECT_EQ(dopri.get_statistics().derivative_evaluations, 7);
  dopri.Step(10.0);
  EXPECT_EQ(dopri.get_statistics().derivative_evaluations, 13);
  dopri.Reset();
  dopri.Step(10.0);
  EXPECT_EQ(dopri.get_statistics().derivative_evaluations, 20);
  // A clock moved by a few ulps (the Simulator skipping a negligible gap) keeps
  // the saved derivative.
  context->SetTime(std::nextafter(context->get_time(), 10.0));
  dopri.Step(10.0);
  EXPECT_EQ(dopri.get_statistics().derivative_evaluations, 26);
}

// A state changed behind the integrator's back must not reuse the old derivative.
TEST(DormandPrince54IntegratorTest, StateChangedOutsideIsNoticed) {
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri({.relative_tolerance = 1e-10, .absolute_tolerance = 1e-12});
  dopri.Initialize(system, context.get());
  dopri.Step(1.0);
  const double t1 = context->get_time();
  context->get_mutable_continuous_state()[0] = 5.0;
  RunTo(dopri, *context, 1.0);
  EXPECT_NEAR(context->get_continuous_state()[0], 5.0 * std::exp(-(1.0 - t1)), 1e-8);
}

TEST(DormandPrince54IntegratorTest, NeverPassesStopTimeAndLandsOnIt) {
  test::HarmonicOscillator system(3.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  for (int k = 1; k <= 37; ++k) {
    const double t_stop = k * 0.1;  // as the Simulator computes event times
    while (context->get_time() < t_stop) {
      dopri.Step(t_stop);
      ASSERT_LE(context->get_time(), t_stop);
    }
    ASSERT_EQ(context->get_time(), t_stop);  // bitwise
  }
  EXPECT_LT((context->get_continuous_state() - system.Exact(3.7)).norm(), 1e-5);
}

// Landing on many stop times shortens some steps but does not shrink the ones after.
TEST(DormandPrince54IntegratorTest, ClippedStepsDoNotShrinkLaterSteps) {
  test::HarmonicOscillator system(1.0);
  auto free_context = system.CreateDefaultContext();
  DormandPrince54Integrator free_run;
  free_run.Initialize(system, free_context.get());
  RunTo(free_run, *free_context, 20.0);

  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator stopped;
  stopped.Initialize(system, context.get());
  const int stops = 20;
  for (int k = 1; k <= stops; ++k) RunTo(stopped, *context, k * 1.0);
  EXPECT_LE(stopped.get_statistics().steps, free_run.get_statistics().steps + stops);
}

TEST(DormandPrince54IntegratorTest, MaxAndInitialStepAreHonoured) {
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri({.initial_step = 1e-3, .max_step = 0.05});
  dopri.Initialize(system, context.get());
  dopri.Step(1.0);
  EXPECT_EQ(context->get_time(), 1e-3);
  RunTo(dopri, *context, 1.0);
  EXPECT_LE(Extra(dopri, "largest_step"), 0.05);
  EXPECT_EQ(Extra(dopri, "smallest_step"), 1e-3);
  EXPECT_GE(dopri.get_statistics().steps, 20);
}

TEST(DormandPrince54IntegratorTest, FailsWithMinStepErrorOnFiniteTimeBlowUp) {
  test::FiniteTimeBlowUp system;  // x = 1/(1 − t)
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  try {
    RunTo(dopri, *context, 2.0);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    // The numerical solution's pole lies within the accumulated error (~1e-6) of 1.
    EXPECT_THAT(e.what(), ContainsRegex("dopri54.*at t = (0\\.9999|1\\.0000).* s the error estimate needs a "
                                        "step of .* s, below the minimum step 1e-14 s"));
    EXPECT_NEAR(e.time(), 1.0, 1e-5);
    EXPECT_EQ(e.system_path(), "blowup");
    // The context is left at the last accepted point, just before the blow-up.
    EXPECT_EQ(context->get_time(), e.time());
    const double x = context->get_continuous_state()[0];
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GT(x, 1e10);
  }
}

TEST(DormandPrince54IntegratorTest, NonFiniteTrialStageRejectsTheStepAndRecovers) {
  // The first step, forced to 5 s, has its fourth stage near x = −15.
  test::DecayUndefinedBeyond system(2.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri({.relative_tolerance = 1e-8, .absolute_tolerance = 1e-10, .initial_step = 5.0});
  dopri.Initialize(system, context.get());
  rled::testing::ScopedAllocationCount allocations;
  RunTo(dopri, *context, 3.0);
  EXPECT_EQ(allocations.count(), 0u) << "the recovery path allocates nothing";
  EXPECT_EQ(context->get_time(), 3.0);
  EXPECT_NEAR(context->get_continuous_state()[0], std::exp(-3.0), 1e-7 * std::exp(-3.0));
  EXPECT_GT(system.nan_evaluations(), 0);
  EXPECT_EQ(Extra(dopri, "non_finite_rejections"), static_cast<double>(system.nan_evaluations()));
  EXPECT_GE(dopri.get_statistics().rejected_steps, system.nan_evaluations());
  // Every evaluation was counted, the NaN ones too: 1 at the start, 6 per accepted
  // step, and per rejected one as many as it got through.
  EXPECT_GT(dopri.get_statistics().derivative_evaluations, 1 + 6 * dopri.get_statistics().steps);
}

// f is NaN for every t > 0.5: no step can get past it, so the step shrinks to the
// minimum, and the error names the state, its system and the time.
TEST(DormandPrince54IntegratorTest, NonFiniteDerivativeThatNoStepAvoidsFailsNamingTheState) {
  test::FunctionSystem system(Eigen::Vector2d(1.0, 0.0),
                              [](double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> xdot) {
                                xdot[0] = -x[0];
                                xdot[1] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
                              });
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  try {
    RunTo(dopri, *context, 2.0);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_THAT(e.what(), ContainsRegex("^the time derivative of state 'x1' \\(index 1 of 'function'\\) is NaN at "
                                        "t = 0\\.500000000000[0-9]* s \\(integrator 'dopri54'\\), at a trial stage of a step from "
                                        "t = 0\\.(5|49999).* s; the step could not be reduced further \\(h = .* s, "
                                        "minimum step 1e-14 s\\)$"));
    EXPECT_GT(e.time(), 0.5);
    EXPECT_LT(e.time(), 0.5 + 1e-12);
    EXPECT_EQ(e.system_path(), "function");
  }
  // Left at the last accepted point, just before 0.5, with finite values.
  EXPECT_LE(context->get_time(), 0.5);
  EXPECT_GT(context->get_time(), 0.5 - 1e-12);
  EXPECT_TRUE(context->get_continuous_state().allFinite());
  EXPECT_NEAR(context->get_continuous_state()[1], 0.5, 1e-9);
  EXPECT_GT(Extra(dopri, "non_finite_rejections"), 10);
}

// A NaN at the accepted point itself cannot be stepped around: it throws at once.
TEST(DormandPrince54IntegratorTest, NonFiniteDerivativeAtTheAcceptedPointThrowsAtOnce) {
  test::FunctionSystem system(Eigen::VectorXd::Constant(1, 3.0),
                              [](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) {
                                xdot[0] = std::abs(x[0]) > 2.0 ? std::numeric_limits<double>::quiet_NaN() : -x[0];
                              });
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  EXPECT_THAT([&] { dopri.Step(1.0); },
              ::testing::ThrowsMessage<SimulationError>(::testing::StrEq(
                  "the time derivative of state 'x0' (index 0 of 'function') is NaN at t = 0 s (integrator 'dopri54')")));
  EXPECT_EQ(dopri.get_statistics().derivative_evaluations, 1);
}

TEST(DormandPrince54IntegratorTest, RunsUnderTheSimulator) {
  test::HarmonicOscillator system(1.0);
  Simulator simulator(system);
  simulator.ResetIntegrator<DormandPrince54Integrator>(
      ErrorControlOptions{.relative_tolerance = 1e-9, .absolute_tolerance = 1e-9});
  simulator.AdvanceTo(5.0);
  EXPECT_EQ(simulator.get_context().get_time(), 5.0);
  EXPECT_LT((simulator.get_context().get_continuous_state() - system.Exact(5.0)).norm(), 1e-7);
  EXPECT_EQ(simulator.get_statistics().integrator, "dopri54");
}

TEST(DormandPrince54IntegratorTest, InvalidOptionsNameTheOption) {
  auto expect_invalid = [](ErrorControlOptions options, const char* pattern) {
    try {
      DormandPrince54Integrator dopri(options);
      ADD_FAILURE() << "expected std::invalid_argument matching " << pattern;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ContainsRegex(pattern));
    }
  };
  const double inf = std::numeric_limits<double>::infinity();
  expect_invalid({.relative_tolerance = -1e-6}, "dopri54.*relative_tolerance = -1e-06");
  expect_invalid({.relative_tolerance = 1.5}, "relative_tolerance = 1.5; it must lie in \\[0, 1\\)");
  expect_invalid({.absolute_tolerance = std::nan("")}, "absolute_tolerance = nan");
  expect_invalid({.relative_tolerance = 0, .absolute_tolerance = 0}, "absolute_tolerance = 0.*positive");
  expect_invalid({.initial_step = -1}, "initial_step = -1");
  expect_invalid({.min_step = inf}, "min_step = inf");
  expect_invalid({.max_step = 0}, "max_step = 0");
  expect_invalid({.min_step = 1, .max_step = 0.5}, "min_step = 1; it must not exceed max_step");
  expect_invalid({.initial_step = 1, .max_step = 0.5}, "initial_step = 1; it must not exceed max_step");
  EXPECT_NO_THROW(DormandPrince54Integrator({.relative_tolerance = 0, .absolute_tolerance = 1e-9}));
}

TEST(DormandPrince54IntegratorTest, StepDoesNotAllocate) {
  test::HarmonicOscillator system(10.0);
  auto context = system.CreateDefaultContext();
  DormandPrince54Integrator dopri;
  dopri.Initialize(system, context.get());
  dopri.Step(10.0);
  rled::testing::ScopedAllocationCount counter;
  for (int k = 1; k <= 50; ++k) {
    RunTo(dopri, *context, k * 0.1);  // clipped steps
    if (k % 10 == 0) dopri.Reset();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(dopri.get_statistics().rejected_steps, 0);  // the rejection path ran too
}

}  // namespace
}  // namespace rled
