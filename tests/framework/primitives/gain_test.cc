#include "rled/framework/primitives/gain.h"

#include <limits>
#include <memory>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "rled/framework/diagram_builder.h"

namespace rled {
namespace {

using test::V;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class ScalarGainTest : public ::testing::Test {
 protected:
  Gain gain_{"g", 2.5, 3};
  std::unique_ptr<Context> context_ = gain_.CreateDefaultContext();
};

TEST_F(ScalarGainTest, PortsAndFeedthrough) {
  ASSERT_EQ(gain_.num_input_ports(), 1);
  ASSERT_EQ(gain_.num_output_ports(), 1);
  EXPECT_EQ(gain_.GetInputPort("u").size(), 3);
  EXPECT_EQ(gain_.GetOutputPort("y").size(), 3);
  EXPECT_TRUE(gain_.HasDirectFeedthrough(0, 0));
  EXPECT_TRUE(gain_.is_scalar());
  EXPECT_EQ(gain_.k(), 2.5);
}

TEST_F(ScalarGainTest, MultipliesEachElement) {
  gain_.get_input_port(0).FixValue(context_.get(), V({1.0, -2.0, 0.5}));
  EXPECT_EQ(gain_.get_output_port(0).Eval(*context_), V({2.5, -5.0, 1.25}));
}

TEST_F(ScalarGainTest, KIsTheScaledIdentity) {
  EXPECT_EQ(gain_.K(), 2.5 * Eigen::MatrixXd::Identity(3, 3));
}

class MatrixGainTest : public ::testing::Test {
 protected:
  static Eigen::MatrixXd K() {
    Eigen::MatrixXd K(2, 3);
    K << 1, 2, 3,
         4, 5, 6;
    return K;
  }
  Gain gain_{"K", K()};
  std::unique_ptr<Context> context_ = gain_.CreateDefaultContext();
};

TEST_F(MatrixGainTest, InputHasKColsAndOutputKRows) {
  EXPECT_EQ(gain_.get_input_port(0).size(), 3);
  EXPECT_EQ(gain_.get_output_port(0).size(), 2);
  EXPECT_TRUE(gain_.HasDirectFeedthrough(0, 0));
  EXPECT_FALSE(gain_.is_scalar());
  EXPECT_EQ(gain_.K(), K());
}

TEST_F(MatrixGainTest, ComputesTheMatrixProduct) {
  gain_.get_input_port(0).FixValue(context_.get(), V({1.0, -1.0, 2.0}));
  // [1 - 2 + 6, 4 - 5 + 12]
  EXPECT_EQ(gain_.get_output_port(0).Eval(*context_), V({5.0, 11.0}));
}

TEST(Gain, LargeMatrixUsesTheSameProduct) {
  // Above 8 x 8 the block switches from a coefficient-wise product to Eigen's gemv.
  const Eigen::MatrixXd K = Eigen::MatrixXd::Ones(9, 12);
  Gain gain("big", K);
  auto context = gain.CreateDefaultContext();
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(12, 1.0, 12.0);
  gain.get_input_port(0).FixValue(context.get(), u);
  EXPECT_EQ(gain.get_output_port(0).Eval(*context), Eigen::VectorXd::Constant(9, 78.0));
}

TEST_F(MatrixGainTest, ScalarAccessorIsAnErrorForAMatrix) {
  EXPECT_THAT([&] { (void)gain_.k(); }, ThrowsMessage<std::logic_error>(HasSubstr("Gain 'K': k() called on a matrix")));
}

TEST(Gain, ChainInADiagramMultipliesTheGains) {
  DiagramBuilder builder("chain");
  const Gain* first = builder.AddSystem<Gain>("g0", 2.0, 2);
  const Gain* previous = first;
  for (int i = 1; i < 5; ++i) {
    const Gain* next = builder.AddSystem<Gain>("g" + std::to_string(i), 2.0, 2);
    builder.Connect(*previous, *next);
    previous = next;
  }
  builder.ExportInput(first->get_input_port(0));
  builder.ExportOutput(previous->get_output_port(0));
  auto diagram = builder.Build();
  EXPECT_TRUE(diagram->HasDirectFeedthrough(0, 0));
  auto context = diagram->CreateDefaultContext();
  diagram->get_input_port(0).FixValue(context.get(), V({1.0, -0.75}));
  EXPECT_EQ(diagram->get_output_port(0).Eval(*context), V({32.0, -24.0}));
}

TEST(Gain, RejectsBadSizesAndNonFiniteGains) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT([] { Gain("g", 1.0, 0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Gain 'g': size = 0 must be >= 1")));
  EXPECT_THAT([&] { Gain("g", inf, 2); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Gain 'g': gain k = inf is not finite")));
  EXPECT_THAT([] { Gain("g", Eigen::MatrixXd(0, 3)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Gain 'g': K.rows() = 0 must be >= 1")));
  EXPECT_THAT([] { Gain("g", Eigen::MatrixXd(2, 0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Gain 'g': K.cols() = 0 must be >= 1")));
  Eigen::MatrixXd K = Eigen::MatrixXd::Ones(2, 3);
  K(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { Gain("Kp", K); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("Gain 'Kp': K(1,2) = nan is not finite")));
}

}  // namespace
}  // namespace rled
