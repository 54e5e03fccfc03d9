#include "rled/framework/integrators/runge_kutta4_integrator.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/error.h"
#include "rled/framework/simulator.h"
#include "rled/tests/support/allocation_counter.h"
#include "test_systems.h"

namespace rled {
namespace {

// Global error at t = 2 of the harmonic oscillator (ω = 2) with step h.
double OscillatorError(double h) {
  test::HarmonicOscillator system(2.0);
  auto context = system.CreateDefaultContext();
  RungeKutta4Integrator rk4(h);
  rk4.Initialize(system, context.get());
  while (context->get_time() < 2.0) rk4.Step(2.0);
  EXPECT_EQ(context->get_time(), 2.0);
  return (context->get_continuous_state() - system.Exact(2.0)).norm();
}

TEST(RungeKutta4IntegratorTest, NameAndKind) {
  RungeKutta4Integrator rk4(0.1);
  EXPECT_EQ(rk4.name(), "rk4");
  EXPECT_FALSE(rk4.is_error_controlled());
}

TEST(RungeKutta4IntegratorTest, OneStepMatchesTaylorSeries) {
  // For x' = −x one RK4 step multiplies x by 1 − h + h²/2 − h³/6 + h⁴/24.
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  RungeKutta4Integrator rk4(0.5);
  rk4.Initialize(system, context.get());
  rk4.Step(1.0);
  const double h = 0.5;
  EXPECT_DOUBLE_EQ(context->get_continuous_state()[0], 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24);
  EXPECT_EQ(rk4.get_statistics().steps, 1);
  EXPECT_EQ(rk4.get_statistics().derivative_evaluations, 4);
}

TEST(RungeKutta4IntegratorTest, FourthOrderConvergence) {
  const double e1 = OscillatorError(0.02);
  const double e2 = OscillatorError(0.01);
  const double e3 = OscillatorError(0.005);
  RecordProperty("error_ratio_h_0.02_0.01", std::to_string(e1 / e2));
  EXPECT_GE(e1 / e2, 14.0);
  EXPECT_LE(e1 / e2, 18.0);
  EXPECT_GE(e2 / e3, 14.0);
  EXPECT_LE(e2 / e3, 18.0);
}

TEST(RungeKutta4IntegratorTest, LandsExactlyOnStopTime) {
  test::HarmonicOscillator system(1.0);
  auto context = system.CreateDefaultContext();
  RungeKutta4Integrator rk4(0.25);
  rk4.Initialize(system, context.get());
  const double t_stop = 0.7;
  int steps = 0;
  while (context->get_time() < t_stop) {
    rk4.Step(t_stop);
    ASSERT_LE(context->get_time(), t_stop);
    ++steps;
  }
  EXPECT_EQ(context->get_time(), t_stop);  // bitwise
  EXPECT_EQ(steps, 3);                     // 0.25, 0.5, then 0.2 to land
}

TEST(RungeKutta4IntegratorTest, RunsUnderTheSimulator) {
  test::HarmonicOscillator system(1.0);
  Simulator simulator(system);
  auto& rk4 = simulator.ResetIntegrator<RungeKutta4Integrator>(0.01);
  EXPECT_EQ(rk4.step_size(), 0.01);
  simulator.AdvanceTo(3.0);
  EXPECT_EQ(simulator.get_context().get_time(), 3.0);
  EXPECT_LT((simulator.get_context().get_continuous_state() - system.Exact(3.0)).norm(), 1e-8);
}

TEST(RungeKutta4IntegratorTest, RejectsBadStepSize) {
  EXPECT_THROW(RungeKutta4Integrator(0.0), std::invalid_argument);
  EXPECT_THROW(RungeKutta4Integrator(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// A fixed-step method cannot shorten its step: a non-finite stage, even one only a
// too-long step reaches, stops the run at once (unlike dopri54 and CVODE).
TEST(RungeKutta4IntegratorTest, NonFiniteStageThrowsAtOnce) {
  test::DecayUndefinedBeyond system(2.0);  // x' = −x, NaN where |x| > 2
  auto context = system.CreateDefaultContext();
  RungeKutta4Integrator rk4(5.0);          // stage 2 at x = −1.5, stage 3 at x = 1 + 2.5·1.5 = 4.75
  rk4.Initialize(system, context.get());
  EXPECT_THAT([&] { rk4.Step(5.0); },
              ::testing::ThrowsMessage<SimulationError>(::testing::StrEq(
                  "the time derivative of state 'x' (index 0 of 'undefined_beyond') is NaN at t = 2.5 s "
                  "(integrator 'rk4')")));
  EXPECT_EQ(system.nan_evaluations(), 1);
}

TEST(RungeKutta4IntegratorTest, StepDoesNotAllocate) {
  test::HarmonicOscillator system(1.0);
  auto context = system.CreateDefaultContext();
  RungeKutta4Integrator rk4(1e-3);
  rk4.Initialize(system, context.get());
  rled::testing::ScopedAllocationCount counter;
  for (int i = 0; i < 100; ++i) rk4.Step(1.0);
  rk4.Step(context->get_time() + 1e-4);  // a shortened step
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace rled
