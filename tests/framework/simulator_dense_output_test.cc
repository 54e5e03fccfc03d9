// Publishing by interpolation (Simulator::set_publish_by_interpolation): periodic
// publishes inside a step run on the integrator's dense output at their exact times.
#include <cmath>
#include <algorithm>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "rled/framework/diagram_builder.h"
#include "rled/framework/integrators/cvode_integrator.h"
#include "rled/framework/integrators/dormand_prince54_integrator.h"
#include "rled/framework/integrators/runge_kutta4_integrator.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"
#include "rled/tests/framework/test_systems.h"

namespace rled {
namespace {

constexpr double kRate = 2.0;
constexpr double kPeriod = 1e-3;

// decay (x' = −2x, x(0) = 1) ─▶ logger (period 1 ms); optionally a discrete
// accumulator of the time every 0.1 s at offset 0.05.
struct Logged {
  std::unique_ptr<Diagram> diagram;
  const VectorLogger* logger = nullptr;
};

Logged MakeLogged(bool with_updates) {
  DiagramBuilder builder("logged");
  auto* decay = builder.AddSystem<testing::Decay>("decay", kRate, 1.0);
  auto* logger = builder.AddSystem<VectorLogger>("logger", 1, kPeriod);
  builder.Connect(*decay, *logger);
  if (with_updates) {
    auto* clock = builder.AddSystem<testing::Clock>("clock");
    auto* accumulator = builder.AddSystem<testing::TestAccumulator>("accumulator", 0.1, 0.05);
    builder.Connect(*clock, *accumulator);
  }
  Logged out;
  out.logger = logger;
  out.diagram = builder.Build();
  return out;
}

struct LoggedRun {
  long steps = 0;
  long interpolated = 0;
  double max_error = 0.0;
  int samples = 0;
  bool times_exact = true;
};

template <class Integrator, class Options>
LoggedRun RunLogged(bool interpolate, Options options, bool with_updates = false) {
  Logged built = MakeLogged(with_updates);
  Simulator simulator(*built.diagram);
  simulator.ResetIntegrator<Integrator>(options);
  simulator.set_publish_by_interpolation(interpolate);
  simulator.AdvanceTo(1.0);
  const VectorLog& log = built.logger->FindLog(*built.diagram, simulator.get_context());
  LoggedRun run;
  run.steps = simulator.get_statistics().steps;
  run.interpolated = simulator.get_statistics().interpolated_publishes;
  run.samples = log.num_samples();
  for (int k = 0; k < log.num_samples(); ++k) {
    if (log.time(k) != kPeriod * k) run.times_exact = false;
    run.max_error = std::max(run.max_error, std::abs(log.sample(k)[0] - std::exp(-kRate * log.time(k))));
  }
  return run;
}

TEST(SimulatorDenseOutputTest, DormandPrinceLogsExactTimesWithinTolerance) {
  ErrorControlOptions options;
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  const LoggedRun stop = RunLogged<DormandPrince54Integrator>(false, options);
  const LoggedRun dense = RunLogged<DormandPrince54Integrator>(true, options);
  EXPECT_EQ(stop.samples, 1001);
  EXPECT_EQ(dense.samples, 1001);
  EXPECT_TRUE(dense.times_exact);
  EXPECT_LT(dense.max_error, 1e-7);
  EXPECT_LT(stop.max_error, 1e-7);
  EXPECT_GE(stop.steps, 1000);
  EXPECT_LT(dense.steps, 100) << "the logger no longer stops the integrator";
  EXPECT_GT(dense.interpolated, 900);
}

TEST(SimulatorDenseOutputTest, CvodeLogsExactTimesWithinTolerance) {
  CvodeOptions options;
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  const LoggedRun stop = RunLogged<CvodeIntegrator>(false, options);
  const LoggedRun dense = RunLogged<CvodeIntegrator>(true, options);
  EXPECT_EQ(dense.samples, 1001);
  EXPECT_TRUE(dense.times_exact);
  EXPECT_LT(dense.max_error, 1e-6);
  EXPECT_LT(stop.max_error, 1e-6);
  EXPECT_GE(stop.steps, 1000);
  EXPECT_LT(dense.steps, stop.steps / 5);
}

TEST(SimulatorDenseOutputTest, DiscreteUpdatesStillLandExactly) {
  ErrorControlOptions options;
  options.relative_tolerance = 1e-8;
  options.absolute_tolerance = 1e-10;
  Logged built = MakeLogged(true);
  Simulator simulator(*built.diagram);
  simulator.ResetIntegrator<DormandPrince54Integrator>(options);
  simulator.set_publish_by_interpolation(true);
  ASSERT_TRUE(simulator.publishes_by_interpolation());
  std::vector<double> times;
  simulator.AddObserver([&](const Context& c) { times.push_back(c.get_time()); });
  simulator.AdvanceTo(1.0);
  double expected_sum = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double tk = 0.05 + 0.1 * k;
    expected_sum += tk;
    EXPECT_NE(std::find(times.begin(), times.end(), tk), times.end()) << "no step ended at " << tk;
  }
  EXPECT_EQ(simulator.get_context().get_discrete_state()[0], expected_sum);
  EXPECT_EQ(built.logger->FindLog(*built.diagram, simulator.get_context()).num_samples(), 1001);
}

TEST(SimulatorDenseOutputTest, FixedStepMethodsStillStopAtPublishTimes) {
  Logged built = MakeLogged(false);
  Simulator simulator(*built.diagram);
  simulator.ResetIntegrator<RungeKutta4Integrator>(0.01);
  simulator.set_publish_by_interpolation(true);
  EXPECT_FALSE(simulator.publishes_by_interpolation());
  simulator.AdvanceTo(0.1);
  EXPECT_EQ(built.logger->FindLog(*built.diagram, simulator.get_context()).num_samples(), 101);
  EXPECT_EQ(simulator.get_statistics().interpolated_publishes, 0);
}

TEST(SimulatorDenseOutputTest, DenseOutputOutsideTheLastStepThrows) {
  testing::Decay decay("decay", kRate, 1.0);
  Simulator simulator(decay);
  simulator.ResetIntegrator<DormandPrince54Integrator>();
  simulator.AdvanceTo(0.5);
  Eigen::VectorXd x(1);
  EXPECT_THROW(simulator.get_integrator().CalcDenseOutput(0.6, x), std::out_of_range);
  simulator.get_mutable_integrator().Reset();
  EXPECT_THROW(simulator.get_integrator().CalcDenseOutput(0.5, x), std::logic_error);
}

}  // namespace
}  // namespace rled
