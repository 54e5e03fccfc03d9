#include "rled/framework/primitives/unit_delay.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/time_function_source.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/primitives/zero_order_hold.h"
#include "rled/framework/simulator.h"

namespace rled {
namespace {

using test::SameBits;
using test::V;
using ::testing::ContainsRegex;
using ::testing::ThrowsMessage;

TEST(UnitDelay, PortsStateAndNoFeedthrough) {
  UnitDelay delay("delay", 3, 0.1, 2);
  EXPECT_EQ(delay.GetInputPort("u").size(), 2);
  EXPECT_EQ(delay.GetOutputPort("y").size(), 2);
  EXPECT_EQ(delay.num_discrete_states(), (3 + 1) * 2);
  EXPECT_EQ(delay.num_continuous_states(), 0);
  EXPECT_FALSE(delay.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(delay.delay(), 3);
  EXPECT_EQ(delay.period(), 0.1);
  EXPECT_EQ(delay.offset(), 0.0);
}

TEST(UnitDelay, InitialValueIsShownAndEachSampleShiftsByOne) {
  UnitDelay delay("delay", 2, 0.1, V({5.0, -5.0}));
  auto context = delay.CreateDefaultContext();
  EXPECT_EQ(delay.get_output_port(0).Eval(*context), V({5.0, -5.0}));
  delay.get_input_port(0).FixValue(context.get(), V({1.0, 2.0}));
  Eigen::VectorXd next = context->get_discrete_state();
  delay.CalcDiscreteUpdate(*context, next);
  EXPECT_EQ(next, V({5.0, -5.0, 5.0, -5.0, 1.0, 2.0}));
}

// u(t) = 4 t sampled every 0.25 s from 0: the sample at t_j is exactly j. A delay of 2
// shows u(t_{j-2}) on (t_j, t_{j+1}]; a logger at exactly t_i records the value before the
// sample at t_i (ZeroOrderHold's timing), so u(t_{i-3}), or the initial -1.
TEST(UnitDelaySimulation, ARampComesOutExactlyTwoSamplesLate) {
  DiagramBuilder builder("delayed");
  auto* ramp = builder.AddSystem<TimeFunctionSource>("ramp", 1,
                                                     [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = 4.0 * t; });
  auto* delay = builder.AddSystem<UnitDelay>("delay", 2, 0.25, V({-1.0}));
  auto* logger = builder.AddSystem<VectorLogger>("log", 1, 0.25);
  builder.Connect(*ramp, *delay);
  builder.Connect(*delay, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(2.0);

  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  const std::vector<double> expected = {-1, -1, -1, 0, 1, 2, 3, 4, 5};  // at t = 0, 0.25, ..., 2
  ASSERT_EQ(log.num_samples(), static_cast<int>(expected.size()));
  for (int i = 0; i < log.num_samples(); ++i) {
    EXPECT_TRUE(SameBits(log.time(i), 0.25 * i)) << i;
    EXPECT_TRUE(SameBits(log.sample(i)[0], expected[static_cast<std::size_t>(i)]))
        << "t = " << log.time(i) << ": " << log.sample(i)[0] << " vs " << expected[static_cast<std::size_t>(i)];
  }
}

// UnitDelay(1) and two ZeroOrderHolds in series, on the same input, offset and period:
// the same values after every step, to the bit.
TEST(UnitDelaySimulation, OneSampleEqualsTwoHoldsInSeries) {
  constexpr double kPeriod = 0.1;
  constexpr double kOffset = 0.03;
  DiagramBuilder builder("compare");
  auto* source = builder.AddSystem<TimeFunctionSource>(
      "f", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y << std::sin(7.0 * t), std::exp(t); });
  auto* delay = builder.AddSystem<UnitDelay>("delay", 1, kPeriod, V({0.5, 0.25}), kOffset);
  auto* hold1 = builder.AddSystem<ZeroOrderHold>("hold1", kPeriod, V({0.5, 0.25}), kOffset);
  auto* hold2 = builder.AddSystem<ZeroOrderHold>("hold2", kPeriod, V({0.5, 0.25}), kOffset);
  auto* delay_log = builder.AddSystem<VectorLogger>("delay_log", 2);
  auto* holds_log = builder.AddSystem<VectorLogger>("holds_log", 2);
  builder.Connect(source->get_output_port(0), delay->get_input_port(0));
  builder.Connect(source->get_output_port(0), hold1->get_input_port(0));
  builder.Connect(*hold1, *hold2);
  builder.Connect(*delay, *delay_log);
  builder.Connect(*hold2, *holds_log);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);

  const VectorLog& a = delay_log->FindLog(*diagram, simulator.get_context());
  const VectorLog& b = holds_log->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(a.num_samples(), b.num_samples());
  ASSERT_GT(a.num_samples(), 10);
  int changed = 0;
  for (int i = 0; i < a.num_samples(); ++i) {
    for (int r = 0; r < 2; ++r) EXPECT_TRUE(SameBits(a.sample(i)[r], b.sample(i)[r])) << "t = " << a.time(i);
    if (a.sample(i)[0] != 0.5) ++changed;
  }
  EXPECT_GT(changed, 5);  // the comparison saw delayed samples, not only the initial value
}

TEST(UnitDelay, RejectsBadDelayPeriodOffsetAndSize) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([] { UnitDelay("d", 0, 0.1, 1); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': delay = 0 must be >= 1")));
  EXPECT_THAT([] { UnitDelay("d", -2, 0.1, 1); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': delay = -2 must be >= 1")));
  EXPECT_THAT([] { UnitDelay("d", 1, 0.0, 1); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': period = 0 must be > 0$")));
  EXPECT_THAT([&] { UnitDelay("d", 1, nan, 1); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': period = nan is not finite$")));
  EXPECT_THAT([] { UnitDelay("d", 1, 0.1, 1, -0.5); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': offset = -0.5 must be >= 0$")));
  EXPECT_THAT([] { UnitDelay("d", 1, 0.1, 0); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^UnitDelay 'd': size = 0 must be >= 1$")));
  EXPECT_THAT([&] { UnitDelay("d", 1, 0.1, V({nan})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^UnitDelay 'd': initial value\\[0\\] = nan is not finite$")));
}

}  // namespace
}  // namespace rled
