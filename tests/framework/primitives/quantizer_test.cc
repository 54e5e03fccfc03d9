#include "rled/framework/primitives/quantizer.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"

namespace rled {
namespace {

using test::V;
using ::testing::ContainsRegex;
using ::testing::ThrowsMessage;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Apply(const Quantizer& quantizer, double u) {
  auto context = quantizer.CreateDefaultContext();
  quantizer.get_input_port(0).FixValue(context.get(), V({u}));
  return quantizer.get_output_port(0).Eval(*context)[0];
}

TEST(Quantizer, PortsAndFeedthrough) {
  Quantizer quantizer("dac", 0.5, 3);
  EXPECT_EQ(quantizer.GetInputPort("u").size(), 3);
  EXPECT_EQ(quantizer.GetOutputPort("y").size(), 3);
  EXPECT_EQ(quantizer.num_discrete_states(), 0);
  EXPECT_EQ(quantizer.num_continuous_states(), 0);
  EXPECT_TRUE(quantizer.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(quantizer.step(), V({0.5, 0.5, 0.5}));
  EXPECT_EQ(quantizer.rounding(), QuantizerRounding::kNearest);
}

// Step 0.5; every input and output below is exact in binary, so EXPECT_EQ is exact.
TEST(Quantizer, NearestRoundsHalfStepsAwayFromZero) {
  const Quantizer q("dac", 0.5);
  EXPECT_EQ(Apply(q, 1.2), 1.0);
  EXPECT_EQ(Apply(q, 1.3), 1.5);
  EXPECT_EQ(Apply(q, -1.2), -1.0);
  EXPECT_EQ(Apply(q, -1.3), -1.5);
  EXPECT_EQ(Apply(q, 2.0), 2.0);
  // Exact half steps: 0.25 / 0.5 = 0.5 -> 1, and 1.25 / 0.5 = 2.5 -> 3 (ties to even
  // would give 2, i.e. 1.0); symmetric for negative inputs.
  EXPECT_EQ(Apply(q, 0.25), 0.5);
  EXPECT_EQ(Apply(q, -0.25), -0.5);
  EXPECT_EQ(Apply(q, 1.25), 1.5);
  EXPECT_EQ(Apply(q, -1.25), -1.5);
}

TEST(Quantizer, FloorCountsWholeStepsPassed) {
  const Quantizer q("encoder", 0.5, 1, QuantizerRounding::kFloor);
  EXPECT_EQ(Apply(q, 1.2), 1.0);
  EXPECT_EQ(Apply(q, 1.49), 1.0);
  EXPECT_EQ(Apply(q, 1.5), 1.5);
  EXPECT_EQ(Apply(q, 1.25), 1.0);
  EXPECT_EQ(Apply(q, -0.2), -0.5);
  EXPECT_EQ(Apply(q, -1.25), -1.5);
  EXPECT_EQ(Apply(q, -1.5), -1.5);
}

TEST(Quantizer, OneStepPerElement) {
  Quantizer quantizer("pair", V({0.5, 2.0}));
  auto context = quantizer.CreateDefaultContext();
  quantizer.get_input_port(0).FixValue(context.get(), V({0.3, 3.0}));
  // 0.3 / 0.5 = 0.6 -> 1 -> 0.5;  3 / 2 = 1.5 -> 2 -> 4.
  EXPECT_EQ(quantizer.get_output_port(0).Eval(*context), V({0.5, 4.0}));
}

TEST(Quantizer, LargeInputsDoNotOverflow) {
  // u / q far beyond any integer type: the result stays a finite double next to u.
  for (QuantizerRounding rounding : {QuantizerRounding::kNearest, QuantizerRounding::kFloor}) {
    const Quantizer fine("fine", 1e-3, 1, rounding);
    for (double u : {1e300, -1e300, 9.3e18, -9.3e18}) {
      const double y = Apply(fine, u);
      EXPECT_TRUE(std::isfinite(y)) << u;
      EXPECT_LE(std::abs(y - u), 4 * std::numeric_limits<double>::epsilon() * std::abs(u)) << u;
    }
    // A whole number of unit steps comes out exactly, 2^53 + 2 included.
    const Quantizer unit("unit", 1.0, 1, rounding);
    EXPECT_EQ(Apply(unit, 9007199254740994.0), 9007199254740994.0);
    EXPECT_EQ(Apply(unit, -1e20), -1e20);
  }
}

TEST(Quantizer, NonFiniteInputPassesThroughSoTheSimulatorSeesIt) {
  for (QuantizerRounding rounding : {QuantizerRounding::kNearest, QuantizerRounding::kFloor}) {
    const Quantizer q("dac", 0.5, 1, rounding);
    EXPECT_TRUE(std::isnan(Apply(q, kNaN)));
    EXPECT_EQ(Apply(q, kInf), kInf);
    EXPECT_EQ(Apply(q, -kInf), -kInf);
  }
}

TEST(Quantizer, RejectsBadStepsAndSizes) {
  EXPECT_THAT([] { Quantizer("dac", 0.0); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': step\\[0\\] = 0 must be > 0$")));
  EXPECT_THAT([] { Quantizer("dac", V({0.1, -0.5})); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': step\\[1\\] = -0.5 must be > 0$")));
  EXPECT_THAT([] { Quantizer("dac", V({kNaN})); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': step\\[0\\] = nan is not finite$")));
  EXPECT_THAT([] { Quantizer("dac", kInf, 2); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': step\\[0\\] = inf is not finite$")));
  EXPECT_THAT([] { Quantizer("dac", 0.1, 0); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': size = 0 must be >= 1$")));
  EXPECT_THAT([] { Quantizer("dac", Eigen::VectorXd()); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^Quantizer 'dac': step size = 0 must be >= 1$")));
}

}  // namespace
}  // namespace rled
