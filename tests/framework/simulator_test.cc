#include "rled/framework/simulator.h"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/framework/diagram_builder.h"
#include "rled/framework/error.h"
#include "rled/framework/integrators/explicit_euler_integrator.h"
#include "rled/framework/integrators/runge_kutta4_integrator.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/tests/framework/test_systems.h"

namespace rled {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(SimulatorTest, DecayMatchesTheExactSolution) {
  testing::Decay decay("decay", 2.0, 1.0);
  Simulator simulator(decay);
  simulator.ResetIntegrator<RungeKutta4Integrator>(1e-3);
  simulator.AdvanceTo(1.0);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-2.0), 1e-12);
  EXPECT_EQ(simulator.get_context().get_time(), 1.0);
  const SimulatorStatistics stats = simulator.get_statistics();
  EXPECT_EQ(stats.integrator, "rk4");
  EXPECT_EQ(stats.steps, 1000);
  EXPECT_EQ(stats.derivative_evaluations, 4000);
  EXPECT_EQ(stats.simulated_time_s, 1.0);
  EXPECT_GT(stats.wall_time_s, 0.0);
  EXPECT_GT(stats.realtime_factor(), 0.0);
}

TEST(SimulatorTest, DefaultIntegratorIsErrorControlled) {
  testing::Decay decay("decay", 1.0, 1.0);
  Simulator simulator(decay);
  EXPECT_TRUE(simulator.get_integrator().is_error_controlled());
  simulator.AdvanceTo(2.0);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-2.0), 1e-5);
}

// clock ─▶ [accumulator, period p]: x_d ← x_d + t at every update.
std::unique_ptr<Diagram> MakeSampler(double period, double offset) {
  DiagramBuilder builder("sampler");
  auto* clock = builder.AddSystem<testing::Clock>("clock");
  auto* accumulator = builder.AddSystem<testing::TestAccumulator>("accumulator", period, offset);
  auto* decay = builder.AddSystem<testing::Decay>("decay", 1.0, 1.0);  // gives the integrator work
  builder.Connect(*clock, *accumulator);
  builder.ExportOutput(accumulator->get_output_port(), "sum");
  builder.ExportOutput(decay->get_output_port(), "x");
  return builder.Build();
}

TEST(SimulatorTest, DiscreteUpdatesHappenExactlyAtTheirTimes) {
  auto diagram = MakeSampler(0.1, 0.05);
  Simulator simulator(*diagram);
  simulator.ResetIntegrator<RungeKutta4Integrator>(0.03);  // a grid unrelated to the period
  std::vector<double> times;
  simulator.AddObserver([&](const Context& c) { times.push_back(c.get_time()); });
  simulator.AdvanceTo(1.0);
  // Updates at 0.05 + 0.1 k for k = 0..9; each adds its own time exactly.
  double expected_sum = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double tk = 0.05 + 0.1 * k;
    expected_sum += tk;
    EXPECT_NE(std::find(times.begin(), times.end(), tk), times.end()) << "no step ended at " << tk;
  }
  EXPECT_EQ(simulator.get_context().get_discrete_state()[0], expected_sum);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 10);
  // The integrator was not allowed across an event: the continuous state is still right.
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-1.0), 1e-8);
}

TEST(SimulatorTest, UpdateAtTheInitialTimeHappensInTheFirstStep) {
  auto diagram = MakeSampler(0.25, 0.0);
  Simulator simulator(*diagram);
  simulator.ResetIntegrator<RungeKutta4Integrator>(0.01);
  simulator.AdvanceTo(1.0);
  // Updates at 0, 0.25, 0.5, 0.75; the one at 1.0 belongs to the next AdvanceTo.
  EXPECT_EQ(simulator.get_context().get_discrete_state()[0], 1.5);
  simulator.AdvanceTo(1.25);
  EXPECT_EQ(simulator.get_context().get_discrete_state()[0], 2.5);
}

// An update that leaves x_d as it was does not reset the integrator (the right-hand
// side did not change); one that changes x_d does.
TEST(SimulatorTest, OnlyUpdatesThatChangeTheDiscreteStateResetTheIntegrator) {
  DiagramBuilder builder("holds");
  auto* zero = builder.AddSystem<ConstantSource>("zero", 0.0);
  auto* still = builder.AddSystem<testing::TestAccumulator>("still", 0.1);
  auto* clock = builder.AddSystem<testing::Clock>("clock");
  auto* moving = builder.AddSystem<testing::TestAccumulator>("moving", 0.25, 0.05);
  builder.AddSystem<testing::Decay>("decay", 1.0, 1.0);
  builder.Connect(*zero, *still);
  builder.Connect(*clock, *moving);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.ResetIntegrator<RungeKutta4Integrator>(0.01);
  simulator.AdvanceTo(1.0);
  const SimulatorStatistics stats = simulator.get_statistics();
  // still: 0, 0.1, ..., 0.9; moving: 0.05, 0.3, 0.55, 0.8 (each adds t > 0).
  EXPECT_EQ(stats.discrete_updates, 13);  // 10 + 4 update times, 0.3 shared by both
  EXPECT_EQ(stats.integrator_resets, 4);
  EXPECT_NEAR(simulator.get_context().get_continuous_state()[0], std::exp(-1.0), 1e-9);
}

TEST(SimulatorTest, PeriodicObserversSeeExactTimes) {
  testing::Decay decay("decay", 1.0, 1.0);
  Simulator simulator(decay);
  simulator.ResetIntegrator<ExplicitEulerIntegrator>(0.07);
  std::vector<double> times;
  simulator.AddObserver([&](const Context& c) { times.push_back(c.get_time()); }, 0.2);
  simulator.AdvanceTo(1.0);
  ASSERT_EQ(times.size(), 6u);  // 0, 0.2, ..., 1.0 (at initialization too)
  for (int k = 0; k < 6; ++k) EXPECT_EQ(times[static_cast<std::size_t>(k)], k == 0 ? 0.0 : 0.2 * k);
}

// x' = 1 until t = 0.5, then NaN: a block that fails part-way.
class FailsAtHalf final : public LeafSystem {
 public:
  FailsAtHalf() : LeafSystem("fails_at_half") {
    DeclareContinuousState(Eigen::Vector2d::Zero(), {"fine", "position"});
    DeclarePerStepPublish(&FailsAtHalf::CountSteps);
    steps_record_ = DeclareRecord<int>(0);
  }
  int steps_record() const { return steps_record_; }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    xdot[0] = 1.0;
    xdot[1] = c.get_time() > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  }
  void CountSteps(const Context& c) const { ++c.get_mutable_record<int>(steps_record_); }
  int steps_record_;
};

TEST(SimulatorTest, NanDerivativeStopsTheRunNamingSystemStateAndTime) {
  DiagramBuilder builder("plant");
  auto* failing = builder.AddSystem<FailsAtHalf>();
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.ResetIntegrator<RungeKutta4Integrator>(0.1);
  try {
    simulator.AdvanceTo(1.0);
    FAIL() << "expected a SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_THAT(e.what(), ContainsRegex("the time derivative of state 'position' \\(index 1 of "
                                        "'plant/fails_at_half'\\) is NaN at t = 0\\.5[0-9]* s"));
    EXPECT_GT(e.time(), 0.5);
    EXPECT_LE(e.time(), 0.6);
  }
  // Nothing is lost: what was recorded before the failure is still there.
  const Context& sub = diagram->GetSubsystemContext(*failing, simulator.get_context());
  EXPECT_EQ(sub.get_record<int>(failing->steps_record()), 6);  // t = 0, 0.1, ..., 0.5
}

TEST(SimulatorTest, NanInitialStateIsCaughtAtInitialization) {
  testing::Decay decay("decay", 1.0, std::numeric_limits<double>::quiet_NaN());
  Simulator simulator(decay);
  EXPECT_THAT([&] { simulator.Initialize(); },
              ThrowsMessage<SimulationError>(HasSubstr("state 'x' (index 0 of 'decay') is NaN at initialization")));
}

TEST(SimulatorTest, InfiniteStateFromAnUnstableStepIsCaught) {
  testing::Decay unstable("unstable", -1e3, 1.0);  // x' = 1000 x with h = 1: grows ×1001 a step
  Simulator simulator(unstable);
  simulator.ResetIntegrator<ExplicitEulerIntegrator>(1.0);
  EXPECT_THAT([&] { simulator.AdvanceTo(1000.0); },
              ThrowsMessage<SimulationError>(ContainsRegex("state 'x' \\(index 0 of 'unstable'\\) is infinite")));
}

TEST(SimulatorTest, BadArgumentsAreNamed) {
  testing::Decay decay("decay", 1.0, 1.0);
  Simulator simulator(decay);
  simulator.AdvanceTo(1.0);
  EXPECT_THAT([&] { simulator.AdvanceTo(0.5); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("AdvanceTo(0.5): the time is already 1 s")));
  EXPECT_THAT([&] { simulator.AddObserver([](const Context&) {}, -1.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("period = -1")));
  testing::Decay other("other", 1.0, 1.0);
  EXPECT_THAT([&] { Simulator wrong(decay, other.CreateDefaultContext()); },
              ThrowsMessage<std::logic_error>(HasSubstr("made by system 'other' was passed to system 'decay'")));
}

TEST(SimulatorTest, SystemWithoutContinuousStateStillSteps) {
  DiagramBuilder builder("discrete_only");
  auto* clock = builder.AddSystem<testing::Clock>("clock");
  auto* accumulator = builder.AddSystem<testing::TestAccumulator>("acc", 0.5);
  builder.Connect(*clock, *accumulator);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(2.0);
  EXPECT_EQ(simulator.get_context().get_discrete_state()[0], 0.0 + 0.5 + 1.0 + 1.5);
}

}  // namespace
}  // namespace rled
