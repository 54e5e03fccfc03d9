#include "rled/framework/primitives/time_function_source.h"

#include <cmath>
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

class TimeFunctionSourceTest : public ::testing::Test {
 protected:
  TimeFunctionSource source_{"ref", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) {
                               y[0] = std::sin(t);
                               y[1] = 3.0 * t;
                             }};
  std::unique_ptr<Context> context_ = source_.CreateDefaultContext();
};

TEST_F(TimeFunctionSourceTest, HasOneOutputAndNoInputs) {
  EXPECT_EQ(source_.num_input_ports(), 0);
  ASSERT_EQ(source_.num_output_ports(), 1);
  EXPECT_EQ(source_.get_output_port(0).get_name(), "y");
  EXPECT_EQ(source_.get_output_port(0).size(), 2);
}

TEST_F(TimeFunctionSourceTest, EvaluatesTheFunctionAtTheContextsTime) {
  EXPECT_EQ(source_.get_output_port(0).Eval(*context_), V({0.0, 0.0}));
  context_->SetTime(0.7);
  EXPECT_EQ(source_.get_output_port(0).Eval(*context_), V({std::sin(0.7), 3.0 * 0.7}));
}

TEST_F(TimeFunctionSourceTest, CalcWritesIntoTheCallersBuffer) {
  context_->SetTime(2.0);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(2, -1.0);
  source_.get_output_port(0).Calc(*context_, y);
  EXPECT_EQ(y, V({std::sin(2.0), 6.0}));
}

TEST(TimeFunctionSource, RejectsABadSizeOrAnEmptyFunction) {
  const auto f = [](double, Eigen::Ref<Eigen::VectorXd> y) { y.setZero(); };
  EXPECT_THAT([&] { TimeFunctionSource("ref", 0, f); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("TimeFunctionSource 'ref': size = 0 must be >= 1")));
  EXPECT_THAT([] { TimeFunctionSource("ref", 1, nullptr); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("TimeFunctionSource 'ref': the function is empty")));
}

}  // namespace
}  // namespace rled
