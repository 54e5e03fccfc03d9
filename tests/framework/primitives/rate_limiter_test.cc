#include "rled/framework/primitives/rate_limiter.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/adder.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/framework/primitives/gain.h"
#include "rled/framework/primitives/time_function_source.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"

namespace rled {
namespace {

using test::SameBits;
using test::V;
using ::testing::ContainsRegex;
using ::testing::ThrowsMessage;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RateLimiter, PortsStateAndNoFeedthrough) {
  RateLimiter limiter("slew", 0.1, 2.0, 3.0, 2, 0.05);
  EXPECT_EQ(limiter.GetInputPort("u").size(), 2);
  EXPECT_EQ(limiter.GetOutputPort("y").size(), 2);
  EXPECT_EQ(limiter.num_discrete_states(), 2);
  EXPECT_EQ(limiter.num_continuous_states(), 0);
  EXPECT_FALSE(limiter.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(limiter.period(), 0.1);
  EXPECT_EQ(limiter.offset(), 0.05);
  EXPECT_EQ(limiter.rising_rate(), V({2.0, 2.0}));
  EXPECT_EQ(limiter.falling_rate(), V({3.0, 3.0}));
  EXPECT_EQ(limiter.GetNextEventTime(0.0), 0.05);
  auto context = limiter.CreateDefaultContext();
  limiter.get_input_port(0).FixValue(context.get(), V({5.0, 5.0}));
  EXPECT_EQ(limiter.get_output_port(0).Eval(*context), V({0.0, 0.0}));  // the state, not u
}

// Period 0.5 and initial (1, -1); rates (2, 4) up and (1, 6) down give at most
// (+1, +2) and (-0.5, -3) per sample.
TEST(RateLimiter, OneSampleClampsTheChangePerElement) {
  RateLimiter limiter("slew", 0.5, V({2.0, 4.0}), V({1.0, 6.0}), V({1.0, -1.0}));
  auto context = limiter.CreateDefaultContext();
  EXPECT_EQ(limiter.get_output_port(0).Eval(*context), V({1.0, -1.0}));
  const auto update = [&](const Eigen::VectorXd& u) {
    limiter.get_input_port(0).FixValue(context.get(), u);
    Eigen::VectorXd next = context->get_discrete_state();
    limiter.CalcDiscreteUpdate(*context, next);
    return next;
  };
  EXPECT_EQ(update(V({5.0, -10.0})), V({2.0, -4.0}));  // both limited
  EXPECT_EQ(update(V({-5.0, 10.0})), V({0.5, 1.0}));   // both limited, the other way
  EXPECT_EQ(update(V({1.75, 0.5})), V({1.75, 0.5}));   // changes 0.75 <= 1 and 1.5 <= 2: taken
  EXPECT_EQ(update(V({0.6, -4.0})), V({0.6, -4.0}));   // changes -0.4 >= -0.5 and -3 >= -3: taken
  const Eigen::VectorXd nan = update(V({kNaN, 0.0}));
  EXPECT_TRUE(std::isnan(nan[0]));
  EXPECT_EQ(nan[1], 0.0);
}

// A step from 0 to 3.5 and, at t = 1, down to -1, sampled every T = 0.125 from t = 0:
// rising 8/s gives +1 per sample, falling 2/s gives -0.25 per sample. Samples k = 0..7
// (t < 1) rise 1, 2, 3, 3.5, 3.5, ...; samples k = 8..25 fall 3.25, 3.0, ..., -1.
TEST(RateLimiterSimulation, StepGivesTheHandComputedRamps) {
  DiagramBuilder builder("slew");
  auto* source = builder.AddSystem<TimeFunctionSource>(
      "step", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = t < 1.0 ? 3.5 : -1.0; });
  auto* limiter = builder.AddSystem<RateLimiter>("slew", 0.125, 8.0, 2.0);
  // Publishes at j·T/2: on the samples (the value held before the sample there) and halfway.
  auto* logger = builder.AddSystem<VectorLogger>("log", 1, 0.0625);
  builder.Connect(*source, *limiter);
  builder.Connect(*limiter, *logger);
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.AdvanceTo(4.0);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 32);  // t = 0, 0.125, ..., 3.875

  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(log.num_samples(), 65);
  // The first samples, by hand: t = 0, 1/16, 2/16, ... (the rise is done after 4 samples).
  const double first[] = {0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 3.5, 3.5};
  for (int j = 0; j < 9; ++j) EXPECT_EQ(log.sample(j)[0], first[j]) << "t = " << log.time(j);
  // t = 1 shows 3.5 (the sample at 1 is not applied yet), t = 1 + 1/16 the first fall.
  EXPECT_EQ(log.sample(16)[0], 3.5);
  EXPECT_EQ(log.sample(17)[0], 3.25);
  EXPECT_EQ(log.sample(18)[0], 3.25);
  EXPECT_EQ(log.sample(19)[0], 3.0);
  for (int j = 0; j < log.num_samples(); ++j) {
    EXPECT_EQ(log.time(j), 0.0625 * j);
    const int n = (j + 1) / 2;  // samples strictly before t = j/16
    const double expected = n <= 8 ? std::min(static_cast<double>(n), 3.5) : std::max(3.5 - 0.25 * (n - 8), -1.0);
    EXPECT_EQ(log.sample(j)[0], expected) << "t = " << log.time(j);
  }
  EXPECT_EQ(log.sample(64)[0], -1.0);  // reached at the sample k = 25, t = 3.125
  EXPECT_EQ(log.sample(50)[0], -0.75);  // t = 3.125: the sample there is not applied yet
  EXPECT_EQ(log.sample(51)[0], -1.0);
}

double Triangle(double t) { return t < 2.0 ? 0.5 * t : 0.5 * (4.0 - t); }

// ±0.5/s is within both limits (1/s up, 0.75/s down), so the held values are the
// input at the latest sample strictly before t, bit for bit, as a ZeroOrderHold's.
TEST(RateLimiterSimulation, ASlowerRampPassesUnchanged) {
  constexpr double kPeriod = 0.1;
  DiagramBuilder builder("slow");
  auto* source = builder.AddSystem<TimeFunctionSource>(
      "triangle", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = Triangle(t); });
  auto* limiter = builder.AddSystem<RateLimiter>("slew", kPeriod, 1.0, 0.75);
  auto* logger = builder.AddSystem<VectorLogger>("log", 1);
  builder.Connect(*source, *limiter);
  builder.Connect(*limiter, *logger);
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.AdvanceTo(4.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_GT(log.num_samples(), 40);
  for (int j = 0; j < log.num_samples(); ++j) {
    const double t = log.time(j);
    double expected = 0.0;  // the initial value
    for (long k = 0; static_cast<double>(k) * kPeriod < t; ++k) expected = Triangle(static_cast<double>(k) * kPeriod);
    EXPECT_TRUE(SameBits(log.sample(j)[0], expected)) << "t = " << t << ": " << log.sample(j)[0] << " vs " << expected;
  }
}

// x_{k+1} = x_k + clamp(1 + 0.5 x_k - x_k, -0.1, 0.1) closed through the limiter: Adder
// and Gain feed through, the limiter does not, so the loop is not algebraic; x climbs
// by 0.1 a sample towards the fixed point 2.
TEST(RateLimiterSimulation, BreaksAnAlgebraicLoop) {
  DiagramBuilder builder("loop");
  auto* one = builder.AddSystem<ConstantSource>("one", 1.0);
  auto* sum = builder.AddSystem<Adder>("sum", 2, 1);
  auto* limiter = builder.AddSystem<RateLimiter>("slew", 0.5, 0.2, 0.2);
  auto* half = builder.AddSystem<Gain>("half", 0.5, 1);
  auto* logger = builder.AddSystem<VectorLogger>("log", 1);
  builder.Connect(one->get_output_port(0), sum->get_input_port(0));
  builder.Connect(half->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *limiter);
  builder.Connect(*limiter, *half);
  builder.Connect(*limiter, *logger);
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.AdvanceTo(2.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(log.num_samples(), 5);  // t = 0 and the 4 sample instants
  for (int j = 0; j < 5; ++j) {
    EXPECT_EQ(log.time(j), 0.5 * j);
    EXPECT_NEAR(log.sample(j)[0], 0.1 * j, 1e-15) << "t = " << log.time(j);  // j samples applied before t
  }
}

TEST(RateLimiter, RejectsBadParameters) {
  const auto throws = [](auto make, const char* regex) {
    EXPECT_THAT(make, ThrowsMessage<std::invalid_argument>(ContainsRegex(regex)));
  };
  throws([] { RateLimiter("rl", 0.0, 1.0, 1.0); }, "^RateLimiter 'rl': period = 0 must be > 0$");
  throws([] { RateLimiter("rl", kNaN, 1.0, 1.0); }, "^RateLimiter 'rl': period = nan is not finite$");
  throws([] { RateLimiter("rl", 0.1, 1.0, 1.0, 1, -0.5); }, "^RateLimiter 'rl': offset = -0.5 must be >= 0$");
  throws([] { RateLimiter("rl", 0.1, 1.0, 1.0, 1, kInf); }, "^RateLimiter 'rl': offset = inf is not finite$");
  throws([] { RateLimiter("rl", 0.1, 1.0, 1.0, 0); }, "^RateLimiter 'rl': size = 0 must be >= 1$");
  throws([] { RateLimiter("rl", 0.1, 0.0, 1.0); }, "^RateLimiter 'rl': rising rate\\[0\\] = 0 must be > 0$");
  throws([] { RateLimiter("rl", 0.1, 1.0, -2.0); }, "^RateLimiter 'rl': falling rate\\[0\\] = -2 must be > 0$");
  throws([] { RateLimiter("rl", 0.1, kInf, 1.0); }, "^RateLimiter 'rl': rising rate\\[0\\] = inf is not finite$");
  throws([] { RateLimiter("rl", 0.1, V({1.0, kNaN}), V({1.0, 1.0}), V({0.0, 0.0})); },
         "^RateLimiter 'rl': rising rate\\[1\\] = nan is not finite$");
  throws([] { RateLimiter("rl", 0.1, V({1.0}), V({1.0, 1.0}), V({0.0, 0.0})); },
         "^RateLimiter 'rl': rising rate has size 1 but the initial value has size 2$");
  throws([] { RateLimiter("rl", 0.1, V({1.0, 1.0}), V({1.0, 1.0, 1.0}), V({0.0, 0.0})); },
         "^RateLimiter 'rl': falling rate has size 3 but the initial value has size 2$");
  throws([] { RateLimiter("rl", 0.1, V({1.0}), V({1.0}), V({kInf})); },
         "^RateLimiter 'rl': initial value\\[0\\] = inf is not finite$");
  throws([] { RateLimiter("rl", 0.1, Eigen::VectorXd(), Eigen::VectorXd(), Eigen::VectorXd()); },
         "^RateLimiter 'rl': initial value size = 0 must be >= 1$");
}

}  // namespace
}  // namespace rled
