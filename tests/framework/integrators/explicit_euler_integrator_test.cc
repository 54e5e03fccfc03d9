#include "rled/framework/integrators/explicit_euler_integrator.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/simulator.h"
#include "rled/tests/support/allocation_counter.h"
#include "test_systems.h"

namespace rled {
namespace {

// Global error at t = 1 of x' = −x, x(0) = 1 with step h.
double DecayError(double h) {
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  ExplicitEulerIntegrator euler(h);
  euler.Initialize(system, context.get());
  while (context->get_time() < 1.0) euler.Step(1.0);
  EXPECT_EQ(context->get_time(), 1.0);
  return std::abs(context->get_continuous_state()[0] - std::exp(-1.0));
}

TEST(ExplicitEulerIntegratorTest, NameAndKind) {
  ExplicitEulerIntegrator euler(0.1);
  EXPECT_EQ(euler.name(), "euler");
  EXPECT_FALSE(euler.is_error_controlled());
  EXPECT_EQ(euler.step_size(), 0.1);
}

TEST(ExplicitEulerIntegratorTest, OneStepIsForwardEuler) {
  test::Decay system(2.0, 3.0);
  auto context = system.CreateDefaultContext();
  ExplicitEulerIntegrator euler(0.1);
  euler.Initialize(system, context.get());
  euler.Step(10.0);
  EXPECT_EQ(context->get_time(), 0.1);
  EXPECT_DOUBLE_EQ(context->get_continuous_state()[0], 3.0 - 0.1 * 2.0 * 3.0);
  EXPECT_EQ(euler.get_statistics().steps, 1);
  EXPECT_EQ(euler.get_statistics().derivative_evaluations, 1);
}

TEST(ExplicitEulerIntegratorTest, FirstOrderConvergence) {
  const double e1 = DecayError(1.0 / 100);
  const double e2 = DecayError(1.0 / 200);
  const double e3 = DecayError(1.0 / 400);
  EXPECT_GT(e1 / e2, 1.8);
  EXPECT_LT(e1 / e2, 2.2);
  EXPECT_GT(e2 / e3, 1.8);
  EXPECT_LT(e2 / e3, 2.2);
}

TEST(ExplicitEulerIntegratorTest, LandsExactlyOnStopTime) {
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  ExplicitEulerIntegrator euler(0.3);
  euler.Initialize(system, context.get());
  const double t_stop = 1.0 / 3.0;  // not a multiple of h: the second step is short
  euler.Step(t_stop);
  EXPECT_EQ(context->get_time(), 0.3);
  euler.Step(t_stop);
  EXPECT_EQ(context->get_time(), t_stop);  // bitwise
  EXPECT_EQ(euler.get_statistics().steps, 2);
}

TEST(ExplicitEulerIntegratorTest, StretchesInsteadOfLeavingASliver) {
  test::Decay system(1.0);
  auto context = system.CreateDefaultContext();
  ExplicitEulerIntegrator euler(0.1);
  euler.Initialize(system, context.get());
  // Ten steps of 0.1 accumulate to 0.9999999999999999, not 1: without stretching
  // an eleventh step of 1e-16 s would follow.
  while (context->get_time() < 1.0) euler.Step(1.0);
  EXPECT_EQ(context->get_time(), 1.0);
  EXPECT_EQ(euler.get_statistics().steps, 10);
}

TEST(ExplicitEulerIntegratorTest, RunsUnderTheSimulator) {
  test::Decay system(1.0);
  Simulator simulator(system);
  simulator.ResetIntegrator<ExplicitEulerIntegrator>(1e-3);
  simulator.AdvanceTo(1.0);
  EXPECT_EQ(simulator.get_context().get_time(), 1.0);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-1.0), 2e-4);
  EXPECT_EQ(simulator.get_statistics().integrator, "euler");
}

TEST(ExplicitEulerIntegratorTest, RejectsBadStepSize) {
  EXPECT_THROW(ExplicitEulerIntegrator(0.0), std::invalid_argument);
  EXPECT_THROW(ExplicitEulerIntegrator(-1.0), std::invalid_argument);
  EXPECT_THROW(ExplicitEulerIntegrator(std::nan("")), std::invalid_argument);
  // The step prints in full, not as std::to_string's "-0.000000".
  EXPECT_THAT([] { ExplicitEulerIntegrator(-1e-9); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::StrEq(
                  "integrator 'euler': step_size = -1e-09 s; it must be positive and finite")));
  EXPECT_THAT([] { ExplicitEulerIntegrator(-0.1 - 0.2); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("step_size = -0.30000000000000004 s")));
}

TEST(ExplicitEulerIntegratorTest, StepDoesNotAllocate) {
  test::HarmonicOscillator system(1.0);
  auto context = system.CreateDefaultContext();
  ExplicitEulerIntegrator euler(1e-3);
  euler.Initialize(system, context.get());
  rled::testing::ScopedAllocationCount counter;
  for (int i = 0; i < 100; ++i) euler.Step(1.0);
  euler.Step(context->get_time() + 1e-4);  // a shortened step
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace rled
