#include "rled/framework/primitives/constant_source.h"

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
using ::testing::ThrowsMessage;

class ConstantSourceTest : public ::testing::Test {
 protected:
  ConstantSource source_{"c", V({1.0, -2.5, 0.1})};
  std::unique_ptr<Context> context_ = source_.CreateDefaultContext();
};

TEST_F(ConstantSourceTest, HasOneOutputAndNoInputs) {
  EXPECT_EQ(source_.num_input_ports(), 0);
  ASSERT_EQ(source_.num_output_ports(), 1);
  EXPECT_EQ(source_.get_output_port(0).get_name(), "y");
  EXPECT_EQ(source_.get_output_port(0).size(), 3);
  EXPECT_EQ(source_.num_continuous_states(), 0);
  EXPECT_EQ(source_.num_discrete_states(), 0);
}

TEST_F(ConstantSourceTest, OutputsTheValueAtEveryTime) {
  EXPECT_EQ(source_.GetOutputPort("y").Eval(*context_), V({1.0, -2.5, 0.1}));
  context_->SetTime(12.5);
  EXPECT_EQ(source_.GetOutputPort("y").Eval(*context_), V({1.0, -2.5, 0.1}));
  EXPECT_EQ(source_.value(), V({1.0, -2.5, 0.1}));
}

TEST(ConstantSource, ScalarConvenienceRepeatsTheValue) {
  ConstantSource source("c", 2.5, 4);
  auto context = source.CreateDefaultContext();
  EXPECT_EQ(source.get_output_port(0).Eval(*context), Eigen::VectorXd::Constant(4, 2.5));
  ConstantSource one("one", -1.0);
  EXPECT_EQ(one.get_output_port(0).size(), 1);
}

TEST(ConstantSource, RejectsAnEmptyValue) {
  EXPECT_THAT([] { ConstantSource("c", Eigen::VectorXd()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ConstantSource 'c': value size = 0 must be >= 1")));
  EXPECT_THAT([] { ConstantSource("c", 1.0, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("ConstantSource 'c': size = 0 must be >= 1")));
}

TEST(ConstantSource, RejectsANonFiniteElementNamingIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { ConstantSource("setpoint", V({0.0, nan})); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("ConstantSource 'setpoint': value[1] = nan is not finite")));
  EXPECT_THAT([] { ConstantSource("c", -std::numeric_limits<double>::infinity(), 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("value[0] = -inf is not finite")));
}

}  // namespace
}  // namespace rled
