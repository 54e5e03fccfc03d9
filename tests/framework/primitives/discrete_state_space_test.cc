#include "rled/framework/primitives/discrete_state_space.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "rled/framework/diagram.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/adder.h"
#include "rled/framework/primitives/constant_source.h"
#include "rled/framework/primitives/gain.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"

namespace rled {
namespace {

using test::V;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

Eigen::MatrixXd M(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> values) {
  Eigen::MatrixXd m(rows, cols);
  auto it = values.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

constexpr double kAlpha = 0.25;

// The α filter y_j = (1−α) y_{j−1} + α u_j, y_{−1} = 0, with state x_j = y_{j−1}:
// x_{j+1} = (1−α) x_j + α u_j and y_j = (1−α) x_j + α u_j (D = α ≠ 0).
std::unique_ptr<DiscreteStateSpace> AlphaFilter(double period) {
  return std::make_unique<DiscreteStateSpace>("alpha", M(1, 1, {1 - kAlpha}), M(1, 1, {kAlpha}), M(1, 1, {1 - kAlpha}),
                            M(1, 1, {kAlpha}), period);
}

// A single-input, single-output filter's response to a unit step, logged every 0.25 s
// over 5 s (its period): the values at t = 0, 0.25, ..., 5.
std::vector<double> StepResponseAtTheSamples(std::unique_ptr<DiscreteStateSpace> filter_block) {
  DiagramBuilder builder("step");
  auto* one = builder.AddSystem<ConstantSource>("one", 1.0);
  auto* filter = builder.AddSystem(std::move(filter_block));
  auto* logger = builder.AddSystem<VectorLogger>("log", 1, 0.25);
  builder.Connect(*one, *filter);
  builder.Connect(*filter, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(5.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  std::vector<double> y;
  for (int j = 0; j < log.num_samples(); ++j) y.push_back(log.sample(j)[0]);
  return y;
}

TEST(DiscreteStateSpace, FeedthroughOnlyWhenDIsNonzero) {
  EXPECT_TRUE(AlphaFilter(0.1)->HasDirectFeedthrough(0, 0));
  const DiscreteStateSpace without_d("lag", M(1, 1, {0.5}), M(1, 1, {0.5}), M(1, 1, {1.0}), M(1, 1, {0.0}), 0.1);
  EXPECT_FALSE(without_d.HasDirectFeedthrough(0, 0));
  EXPECT_EQ(without_d.num_discrete_states(), 1);
  EXPECT_EQ(without_d.num_continuous_states(), 0);
}

// Step response of the α filter, logged at the samples t_j = 0.25 j: a logger at t_j sees
// the state before the sample at t_j, x_j, and the input now, so y_j = 1 − (1−α)^{j+1}.
TEST(DiscreteStateSpaceSimulation, AlphaFilterStepResponseAtTheSamples) {
  const std::vector<double> y = StepResponseAtTheSamples(AlphaFilter(0.25));
  ASSERT_EQ(y.size(), 21u);
  // By hand: y_0 = α, y_1 = 0.75·0.25 + 0.25, ... (all exact in binary).
  EXPECT_EQ(y[0], 0.25);
  EXPECT_EQ(y[1], 0.4375);
  EXPECT_EQ(y[2], 0.578125);
  EXPECT_EQ(y[3], 0.68359375);
  for (size_t j = 0; j < y.size(); ++j)
    EXPECT_NEAR(y[j], 1.0 - std::pow(1.0 - kAlpha, static_cast<double>(j + 1)), 1e-15) << "sample " << j;
}

// The same filter with D = 0 (y = x): one sample later, y logged at t_j is 1 − (1−α)^j.
TEST(DiscreteStateSpaceSimulation, StrictlyProperFilterIsOneSampleLater) {
  const std::vector<double> y = StepResponseAtTheSamples(std::make_unique<DiscreteStateSpace>(
      "lag", M(1, 1, {1 - kAlpha}), M(1, 1, {kAlpha}), M(1, 1, {1.0}), M(1, 1, {0.0}), 0.25));
  ASSERT_EQ(y.size(), 21u);
  for (size_t j = 0; j < y.size(); ++j)
    EXPECT_NEAR(y[j], 1.0 - std::pow(1.0 - kAlpha, static_cast<double>(j)), 1e-15) << "sample " << j;
}

// A = [0.9 0.1; 0 0.8] has A^j = [0.9^j, 0.9^j − 0.8^j; 0, 0.8^j] (distinct eigenvalues
// 0.9, 0.8; the off-diagonal is 0.1·(0.9^j − 0.8^j)/(0.9 − 0.8)). Free response from
// x_0 = (1, 2) with y = x, logged at the samples: x_j = A^j x_0.
TEST(DiscreteStateSpaceSimulation, TwoStateFreeResponseIsPowersOfA) {
  DiagramBuilder builder("free");
  auto* zero = builder.AddSystem<ConstantSource>("zero", 0.0);
  auto* system = builder.AddSystem<DiscreteStateSpace>(
      "two", M(2, 2, {0.9, 0.1, 0.0, 0.8}), M(2, 1, {0.0, 1.0}), Eigen::MatrixXd::Identity(2, 2),
      Eigen::MatrixXd::Zero(2, 1), 0.5, V({1.0, 2.0}));
  auto* logger = builder.AddSystem<VectorLogger>("log", 2, 0.5);
  builder.Connect(*zero, *system);
  builder.Connect(*system, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(20.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(log.num_samples(), 41);
  for (int j = 0; j < log.num_samples(); ++j) {
    const double a = std::pow(0.9, j);
    const double b = std::pow(0.8, j);
    EXPECT_NEAR(log.sample(j)[0], a + 2.0 * (a - b), 1e-14) << "t = " << log.time(j);
    EXPECT_NEAR(log.sample(j)[1], 2.0 * b, 1e-14) << "t = " << log.time(j);
  }
  // The off-diagonal coupling is visible: without it x_10[0] would be 0.9^10 ≈ 0.35.
  EXPECT_GT(log.sample(10)[0] - std::pow(0.9, 10), 0.4);
}

// Feedback u = 1 + 0.5 y around each filter: the D = 0 one closes, the D ≠ 0 one is an
// algebraic loop.
std::unique_ptr<Diagram> Loop(std::unique_ptr<DiscreteStateSpace> filter) {
  DiagramBuilder builder("loop");
  auto* one = builder.AddSystem<ConstantSource>("one", 1.0);
  auto* sum = builder.AddSystem<Adder>("sum", 2, 1);
  auto* block = builder.AddSystem(std::move(filter));
  auto* half = builder.AddSystem<Gain>("half", 0.5, 1);
  builder.Connect(one->get_output_port(0), sum->get_input_port(0));
  builder.Connect(half->get_output_port(0), sum->get_input_port(1));
  builder.Connect(*sum, *block);
  builder.Connect(*block, *half);
  return builder.Build();
}

TEST(DiscreteStateSpaceSimulation, OnlyAZeroDFilterBreaksAnAlgebraicLoop) {
  EXPECT_NO_THROW(Loop(std::make_unique<DiscreteStateSpace>("lag", M(1, 1, {0.5}), M(1, 1, {0.5}), M(1, 1, {1.0}),
                                                             M(1, 1, {0.0}), 0.1)));
  EXPECT_THAT([] { Loop(AlphaFilter(0.1)); }, ThrowsMessage<std::logic_error>(HasSubstr("algebraic loop")));
}

TEST(DiscreteStateSpace, RejectsWrongSizesAndValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Ones(3, 2);
  const Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 1);
  EXPECT_NO_THROW(DiscreteStateSpace("s", A, B, C, D, 0.1));
  EXPECT_THAT([&] { DiscreteStateSpace("s", Eigen::MatrixXd::Ones(2, 3), B, C, D, 0.1); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': A is 2 x 3; expected 2 x 2$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, Eigen::MatrixXd::Ones(3, 1), C, D, 0.1); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': B is 3 x 1; expected 2 x 1$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, Eigen::MatrixXd::Ones(3, 1), D, 0.1); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': C is 3 x 1; expected 3 x 2$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, C, Eigen::MatrixXd::Zero(1, 1), 0.1); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': D is 1 x 1; expected 3 x 1$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", Eigen::MatrixXd(0, 0), B, C, D, 0.1); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': A.rows\\(\\) \\(the state size\\) = 0 must be >= 1$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, C, D, 0.1, V({1.0})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteStateSpace 's': x0 has size 1; expected 2 \\(A.rows\\(\\)\\)$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, C, D, 0.1, V({1.0, nan})); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^DiscreteStateSpace 's': x0\\[1\\] = nan is not finite$")));
  Eigen::MatrixXd bad = A;
  bad(1, 0) = nan;
  EXPECT_THAT([&] { DiscreteStateSpace("s", bad, B, C, D, 0.1); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^DiscreteStateSpace 's': A\\(1,0\\) = nan is not finite$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, C, D, -1.0); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^DiscreteStateSpace 's': period = -1 must be > 0$")));
  EXPECT_THAT([&] { DiscreteStateSpace("s", A, B, C, D, 0.1, -0.2); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^DiscreteStateSpace 's': offset = -0.2 must be >= 0$")));
}

}  // namespace
}  // namespace rled
