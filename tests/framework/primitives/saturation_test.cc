#include "rled/framework/primitives/saturation.h"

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
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::ThrowsMessage;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class SaturationTest : public ::testing::Test {
 protected:
  Saturation saturation_{"vmax", V({-1.0, -2.0, -kInf}), V({1.0, 2.0, 0.5})};
  std::unique_ptr<Context> context_ = saturation_.CreateDefaultContext();

  Eigen::VectorXd Apply(const Eigen::VectorXd& u) {
    saturation_.get_input_port(0).FixValue(context_.get(), u);
    return saturation_.get_output_port(0).Eval(*context_);
  }
};

TEST_F(SaturationTest, PortsAndFeedthrough) {
  EXPECT_EQ(saturation_.GetInputPort("u").size(), 3);
  EXPECT_EQ(saturation_.GetOutputPort("y").size(), 3);
  EXPECT_TRUE(saturation_.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(saturation_.lower(), V({-1.0, -2.0, -kInf}));
  EXPECT_EQ(saturation_.upper(), V({1.0, 2.0, 0.5}));
}

TEST_F(SaturationTest, ClampsBelowPassesInsideClampsAbove) {
  EXPECT_EQ(Apply(V({-3.0, 1.5, 7.0})), V({-1.0, 1.5, 0.5}));
  EXPECT_EQ(Apply(V({0.25, -9.0, -1e300})), V({0.25, -2.0, -1e300}));
  EXPECT_EQ(Apply(V({1.0, -2.0, 0.5})), V({1.0, -2.0, 0.5}));  // on the limits
}

TEST_F(SaturationTest, NaNPassesThroughSoTheSimulatorSeesIt) {
  const Eigen::VectorXd y = Apply(V({kNaN, 0.0, kNaN}));
  EXPECT_TRUE(std::isnan(y[0]));
  EXPECT_EQ(y[1], 0.0);
  EXPECT_TRUE(std::isnan(y[2]));
}

TEST(Saturation, ScalarLimitsApplyToEveryElement) {
  Saturation saturation("tau", -5.0, 5.0, 2);
  auto context = saturation.CreateDefaultContext();
  saturation.get_input_port(0).FixValue(context.get(), V({-6.0, 4.0}));
  EXPECT_EQ(saturation.get_output_port(0).Eval(*context), V({-5.0, 4.0}));
  EXPECT_EQ(Saturation("one", 0.0, 1.0).get_input_port(0).size(), 1);
}

TEST(Saturation, EqualLimitsAreAllowed) {
  Saturation pin("pin", 2.0, 2.0);
  auto context = pin.CreateDefaultContext();
  pin.get_input_port(0).FixValue(context.get(), V({-1.0}));
  EXPECT_EQ(pin.get_output_port(0).Eval(*context), V({2.0}));
}

TEST(Saturation, LowerAboveUpperNamesTheElementAndBothValues) {
  EXPECT_THAT([] { Saturation("sat", V({0.0, 3.0}), V({1.0, 2.5})); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("Saturation 'sat': lower\\[1\\] = 3 > upper\\[1\\] = 2.5")));
  EXPECT_THAT([] { Saturation("sat", 1.0, -1.0, 3); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Saturation 'sat': lower[0] = 1 > upper[0] = -1")));
}

TEST(Saturation, RejectsMismatchedSizesEmptyLimitsAndNaN) {
  EXPECT_THAT([] { Saturation("sat", V({0.0, 1.0}), V({1.0})); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Saturation 'sat': lower has size 2 but upper has size 1")));
  EXPECT_THAT([] { Saturation("sat", Eigen::VectorXd(), Eigen::VectorXd()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Saturation 'sat': lower size = 0 must be >= 1")));
  EXPECT_THAT([] { Saturation("sat", 0.0, 1.0, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Saturation 'sat': size = 0 must be >= 1")));
  EXPECT_THAT([] { Saturation("sat", V({0.0, kNaN}), V({1.0, 1.0})); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Saturation 'sat': lower[1] is NaN")));
  EXPECT_THAT([] { Saturation("sat", V({0.0}), V({kNaN})); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Saturation 'sat': upper[0] is NaN")));
}

}  // namespace
}  // namespace rled
