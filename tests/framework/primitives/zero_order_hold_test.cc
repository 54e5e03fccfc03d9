#include "rled/framework/primitives/zero_order_hold.h"

#include <algorithm>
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
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ZeroOrderHoldTest : public ::testing::Test {
 protected:
  ZeroOrderHold zoh_{"zoh", 0.1, 2};
  std::unique_ptr<Context> context_ = zoh_.CreateDefaultContext();
};

TEST_F(ZeroOrderHoldTest, PortsStateAndNoFeedthrough) {
  EXPECT_EQ(zoh_.GetInputPort("u").size(), 2);
  EXPECT_EQ(zoh_.GetOutputPort("y").size(), 2);
  EXPECT_EQ(zoh_.num_discrete_states(), 2);
  EXPECT_EQ(zoh_.num_continuous_states(), 0);
  EXPECT_FALSE(zoh_.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(zoh_.period(), 0.1);
  EXPECT_EQ(zoh_.offset(), 0.0);
}

TEST_F(ZeroOrderHoldTest, OutputIsTheHeldValueNotTheInput) {
  zoh_.get_input_port(0).FixValue(context_.get(), V({3.0, 4.0}));
  EXPECT_EQ(zoh_.get_output_port(0).Eval(*context_), V({0.0, 0.0}));
  EXPECT_EQ(zoh_.GetHeldValue(*context_), V({0.0, 0.0}));
}

TEST_F(ZeroOrderHoldTest, UpdateAtASampleTimeTakesTheInput) {
  zoh_.get_input_port(0).FixValue(context_.get(), V({3.0, 4.0}));
  EXPECT_TRUE(zoh_.HasDiscreteUpdateAt(0.0));
  Eigen::VectorXd next = context_->get_discrete_state();
  zoh_.CalcDiscreteUpdate(*context_, next);
  EXPECT_EQ(next, V({3.0, 4.0}));
}

TEST_F(ZeroOrderHoldTest, SampleTimesAreOffsetPlusKPeriod) {
  EXPECT_EQ(zoh_.GetNextEventTime(0.0), 0.1);
  EXPECT_EQ(zoh_.GetNextEventTime(0.1), 2 * 0.1);
  EXPECT_FALSE(zoh_.HasDiscreteUpdateAt(0.05));
  ZeroOrderHold late("late", 0.5, 1, 0.25);
  EXPECT_EQ(late.GetNextEventTime(0.0), 0.25);
  EXPECT_EQ(late.GetNextEventTime(0.25), 0.75);
  EXPECT_FALSE(late.HasDiscreteUpdateAt(0.0));
}

TEST_F(ZeroOrderHoldTest, SetHeldValuePerContext) {
  auto other = zoh_.CreateDefaultContext();
  zoh_.SetHeldValue(context_.get(), V({-1.0, 2.0}));
  EXPECT_EQ(zoh_.get_output_port(0).Eval(*context_), V({-1.0, 2.0}));
  EXPECT_EQ(zoh_.get_output_port(0).Eval(*other), V({0.0, 0.0}));
  EXPECT_THAT([&] { zoh_.SetHeldValue(context_.get(), V({1.0})); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("ZeroOrderHold 'zoh': SetHeldValue: value has size 1 but the block holds 2")));
}

TEST(ZeroOrderHold, InitialValueIsTheDefaultState) {
  ZeroOrderHold zoh("zoh", 0.01, V({0.5, -0.5, 7.0}));
  EXPECT_EQ(zoh.get_input_port(0).size(), 3);
  auto context = zoh.CreateDefaultContext();
  EXPECT_EQ(zoh.get_output_port(0).Eval(*context), V({0.5, -0.5, 7.0}));
  zoh.SetHeldValue(context.get(), V({0.0, 0.0, 0.0}));
  zoh.SetDefaultState(context.get());
  EXPECT_EQ(zoh.GetHeldValue(*context), V({0.5, -0.5, 7.0}));
}

TEST(ZeroOrderHold, RejectsBadPeriodOffsetSizeAndInitialValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT([] { ZeroOrderHold("zoh", 0.0, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': period = 0 must be > 0")));
  EXPECT_THAT([] { ZeroOrderHold("zoh", -0.1, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': period = -0.1 must be > 0")));
  EXPECT_THAT([&] { ZeroOrderHold("zoh", nan, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': period = nan is not finite")));
  EXPECT_THAT([&] { ZeroOrderHold("zoh", inf, 1); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': period = inf is not finite")));
  EXPECT_THAT([] { ZeroOrderHold("zoh", 0.1, 1, -0.01); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': offset = -0.01 must be >= 0")));
  EXPECT_THAT([] { ZeroOrderHold("zoh", 0.1, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ZeroOrderHold 'zoh': size = 0 must be >= 1")));
  EXPECT_THAT([&] { ZeroOrderHold("zoh", 0.1, V({1.0, nan})); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("ZeroOrderHold 'zoh': initial value[1] = nan is not finite")));
}

// The value a hold with samples at offset + k·period shows at time t: the input at the
// latest sample strictly before t. A sample due exactly at t is applied at the start of
// the step that leaves t (Simulator, step 1), after the publishes at t (step 4) ran.
double ExpectedHeld(double t, double period, double offset, double initial, double (*f)(double)) {
  double held = initial;
  for (long k = 0;; ++k) {
    const double sample_time = offset + static_cast<double>(k) * period;  // as System::NextPeriodicTime
    if (!(sample_time < t)) return held;
    held = f(sample_time);
  }
}

double Excitation(double t) { return std::exp(t) * std::sin(3.0 * t) + 0.5; }

TEST(ZeroOrderHoldSimulation, SamplesExactlyAtOffsetPlusKPeriod) {
  constexpr double kPeriod = 0.1;
  constexpr double kOffset = 0.05;
  constexpr double kInitial = -7.0;
  DiagramBuilder builder("sampled");
  auto* source = builder.AddSystem<TimeFunctionSource>(
      "f", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = Excitation(t); });
  auto* zoh = builder.AddSystem<ZeroOrderHold>("zoh", kPeriod, V({kInitial}), kOffset);
  // One logger after every step, one at a period that falls between the samples.
  auto* every_step = builder.AddSystem<VectorLogger>("every_step", 1);
  auto* periodic = builder.AddSystem<VectorLogger>("periodic", 1, 0.025);
  builder.Connect(*source, *zoh);
  builder.Connect(*zoh, *every_step);
  builder.Connect(zoh->get_output_port(0), periodic->get_input_port(0));
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  EXPECT_EQ(simulator.get_statistics().discrete_updates, 10);  // 0.05, 0.15, ..., 0.95

  for (const VectorLogger* logger : {every_step, periodic}) {
    const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
    ASSERT_GT(log.num_samples(), 10) << logger->get_name();
    for (int k = 0; k < log.num_samples(); ++k) {
      const double t = log.time(k);
      const double expected = ExpectedHeld(t, kPeriod, kOffset, kInitial, &Excitation);
      EXPECT_TRUE(SameBits(log.sample(k)[0], expected))
          << logger->get_name() << " sample " << k << " at t = " << t << ": " << log.sample(k)[0] << " vs " << expected;
    }
  }
  // The per-step logger saw every sample instant, exactly.
  const VectorLog& log = every_step->FindLog(*diagram, simulator.get_context());
  for (long k = 0; k < 10; ++k) {
    const double sample_time = kOffset + static_cast<double>(k) * kPeriod;
    EXPECT_NE(std::find(log.times().begin(), log.times().end(), sample_time), log.times().end())
        << "no step ended at t = " << sample_time;
  }
}

// x_{k+1} = 0.5 x_k + 1 closed through a hold: Adder and Gain feed through, the hold
// does not, so the loop is not algebraic.
TEST(ZeroOrderHoldSimulation, BreaksAnAlgebraicLoop) {
  DiagramBuilder builder("loop");
  auto* one = builder.AddSystem<ConstantSource>("one", 1.0);
  auto* sum = builder.AddSystem<Adder>("sum", 2, 1);
  auto* zoh = builder.AddSystem<ZeroOrderHold>("zoh", 0.1, 1);
  auto* half = builder.AddSystem<Gain>("half", 0.5, 1);
  auto* logger = builder.AddSystem<VectorLogger>("log", 1);
  builder.Connect(one->get_output_port(0), sum->get_input_port(0));
  builder.Connect(half->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *zoh);
  builder.Connect(*zoh, *half);
  builder.Connect(*zoh, *logger);
  auto diagram = builder.Build();

  Simulator simulator(*diagram);
  simulator.AdvanceTo(1.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(log.num_samples(), 11);  // t = 0 and the 10 sample instants
  double x = 0.0;
  for (int k = 0; k < log.num_samples(); ++k) {
    EXPECT_TRUE(SameBits(log.time(k), static_cast<double>(k) * 0.1)) << k;
    EXPECT_EQ(log.sample(k)[0], x) << "t = " << log.time(k);
    x = 0.5 * x + 1.0;
  }
}

TEST(ZeroOrderHoldSimulation, WithoutTheHoldTheSameLoopIsAlgebraic) {
  DiagramBuilder builder("loop");
  auto* one = builder.AddSystem<ConstantSource>("one", 1.0);
  auto* sum = builder.AddSystem<Adder>("sum", 2, 1);
  auto* half = builder.AddSystem<Gain>("half", 0.5, 1);
  builder.Connect(one->get_output_port(0), sum->get_input_port(0));
  builder.Connect(half->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *half);
  EXPECT_THAT([&] { builder.Build(); }, ThrowsMessage<std::logic_error>(HasSubstr("algebraic loop")));
}

}  // namespace
}  // namespace rled
