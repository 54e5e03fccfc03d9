#include "rled/framework/primitives/discrete_transfer_function.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "primitives_test_util.h"
#include "rled/framework/diagram.h"
#include "rled/framework/diagram_builder.h"
#include "rled/framework/primitives/time_function_source.h"
#include "rled/framework/primitives/vector_logger.h"
#include "rled/framework/simulator.h"

namespace rled {
namespace {

using test::V;
using ::testing::ContainsRegex;
using ::testing::ThrowsMessage;

// y_j from the difference equation a_0 y_j + Σ_{i≥1} a_i y_{j−i} = Σ_i b_i u_{j−i}, with
// zero values before j = 0: the truth the realization is checked against.
std::vector<double> DifferenceEquation(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                                       const std::vector<double>& u) {
  std::vector<double> y(u.size(), 0.0);
  for (std::size_t j = 0; j < u.size(); ++j) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < b.size(); ++i)
      if (static_cast<std::size_t>(i) <= j) sum += b[i] * u[j - static_cast<std::size_t>(i)];
    for (Eigen::Index i = 1; i < a.size(); ++i)
      if (static_cast<std::size_t>(i) <= j) sum -= a[i] * y[j - static_cast<std::size_t>(i)];
    y[j] = sum / a[0];
  }
  return y;
}

// The block's y_j: the output read with u_j applied to the state before the sample at
// t_j, then the sample taken. Dependency checking makes an output that reads an input it
// does not declare throw.
std::vector<double> BlockResponse(const DiscreteStateSpace& block, const std::vector<double>& u) {
  auto context = block.CreateDefaultContext();
  context->EnableDependencyChecking();
  std::vector<double> y;
  Eigen::VectorXd next(block.num_discrete_states());
  for (double u_j : u) {
    block.get_input_port(0).FixValue(context.get(), V({u_j}));
    y.push_back(block.get_output_port(0).Eval(*context)[0]);
    block.CalcDiscreteUpdate(*context, next);
    context->SetDiscreteState(next);
  }
  return y;
}

// A third-order filter with a_0 ≠ 1 (so the normalization matters), a numerator shorter
// than the denominator, and b_0 ≠ 0 (feedthrough).
const Eigen::VectorXd kNum = V({0.5, -0.2, 0.3});
const Eigen::VectorXd kDen = V({2.0, -1.1, 0.5, -0.08});

TEST(DiscreteTransferFunction, ImpulseResponseEqualsTheDifferenceEquation) {
  const auto block = MakeDiscreteTransferFunction("h", kNum, kDen, 0.1);
  EXPECT_EQ(block->num_discrete_states(), 3);
  EXPECT_TRUE(block->HasDirectFeedthrough(0, 0));
  std::vector<double> impulse(40, 0.0);
  impulse[0] = 1.0;
  const std::vector<double> expected = DifferenceEquation(kNum, kDen, impulse);
  const std::vector<double> actual = BlockResponse(*block, impulse);
  EXPECT_EQ(expected[0], 0.25);  // b_0 / a_0
  for (std::size_t j = 0; j < impulse.size(); ++j) EXPECT_NEAR(actual[j], expected[j], 1e-15) << "j = " << j;
  EXPECT_GT(std::abs(expected[5]), 1e-3);  // still ringing: the comparison is not of zeros
}

TEST(DiscreteTransferFunction, ResponseToAnArbitraryInputEqualsTheDifferenceEquation) {
  const auto block = MakeDiscreteTransferFunction("h", kNum, kDen, 0.1);
  std::vector<double> u;
  for (int j = 0; j < 60; ++j) u.push_back(std::sin(0.7 * j) + 0.3 * std::cos(2.1 * j));
  const std::vector<double> expected = DifferenceEquation(kNum, kDen, u);
  const std::vector<double> actual = BlockResponse(*block, u);
  for (std::size_t j = 0; j < u.size(); ++j) EXPECT_NEAR(actual[j], expected[j], 1e-14) << "j = " << j;
}

// The same in a Simulator run, logged at the samples: the input is 1 at t_0 = 0 only.
TEST(DiscreteTransferFunction, ImpulseResponseInASimulation) {
  constexpr double kPeriod = 0.25;
  DiagramBuilder builder("impulse");
  auto* impulse = builder.AddSystem<TimeFunctionSource>(
      "impulse", 1, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y[0] = t < 0.5 * kPeriod ? 1.0 : 0.0; });
  auto* filter = builder.AddSystem(MakeDiscreteTransferFunction("h", kNum, kDen, kPeriod));
  auto* logger = builder.AddSystem<VectorLogger>("log", 1, kPeriod);
  builder.Connect(*impulse, *filter);
  builder.Connect(*filter, *logger);
  auto diagram = builder.Build();
  Simulator simulator(*diagram);
  simulator.AdvanceTo(5.0);
  const VectorLog& log = logger->FindLog(*diagram, simulator.get_context());
  ASSERT_EQ(log.num_samples(), 21);
  std::vector<double> u(21, 0.0);
  u[0] = 1.0;
  const std::vector<double> expected = DifferenceEquation(kNum, kDen, u);
  for (int j = 0; j < log.num_samples(); ++j)
    EXPECT_NEAR(log.sample(j)[0], expected[static_cast<std::size_t>(j)], 1e-15) << "t = " << log.time(j);
}

TEST(DiscreteTransferFunction, StrictlyProperHasNoFeedthroughAndTheCanonicalMatrices) {
  // y_j − 0.5 y_{j−1} = 0.5 u_{j−1}: A = 0.5, B = 1, C = 0.5, D = 0.
  const StateSpaceMatrices m = DiscreteTransferFunctionRealization("lag", V({0.0, 0.5}), V({1.0, -0.5}));
  EXPECT_EQ(m.A, Eigen::MatrixXd::Constant(1, 1, 0.5));
  EXPECT_EQ(m.B, Eigen::MatrixXd::Constant(1, 1, 1.0));
  EXPECT_EQ(m.C, Eigen::MatrixXd::Constant(1, 1, 0.5));
  EXPECT_EQ(m.D, Eigen::MatrixXd::Zero(1, 1));
  const auto block = MakeDiscreteTransferFunction("lag", V({0.0, 0.5}), V({1.0, -0.5}), 0.1);
  EXPECT_FALSE(block->HasDirectFeedthrough(0, 0));
  const std::vector<double> impulse = {1.0, 0.0, 0.0, 0.0, 0.0};
  const std::vector<double> expected = {0.0, 0.5, 0.25, 0.125, 0.0625};  // by hand
  EXPECT_EQ(DifferenceEquation(V({0.0, 0.5}), V({1.0, -0.5}), impulse), expected);
  EXPECT_EQ(BlockResponse(*block, impulse), expected);
}

TEST(DiscreteTransferFunction, RejectsBadCoefficients) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([] { DiscreteTransferFunctionRealization("h", V({1.0}), V({1.0})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteTransferFunction 'h': denominator has 1 coefficients; needs at least 2")));
  EXPECT_THAT([] { DiscreteTransferFunctionRealization("h", V({1.0, 2.0, 3.0}), V({1.0, 0.5})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteTransferFunction 'h': numerator has 3 coefficients; needs 1 to 2")));
  EXPECT_THAT([] { DiscreteTransferFunctionRealization("h", Eigen::VectorXd(0), V({1.0, 0.5})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteTransferFunction 'h': numerator has 0 coefficients")));
  EXPECT_THAT([] { DiscreteTransferFunctionRealization("h", V({1.0}), V({0.0, 0.5})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteTransferFunction 'h': denominator\\[0\\] = 0; the leading coefficient")));
  EXPECT_THAT([&] { DiscreteTransferFunctionRealization("h", V({1.0, nan}), V({1.0, 0.5})); },
              ThrowsMessage<std::invalid_argument>(
                  ContainsRegex("^DiscreteTransferFunction 'h': numerator\\[1\\] = nan is not finite$")));
  EXPECT_THAT([] { MakeDiscreteTransferFunction("h", V({1.0}), V({1.0, 0.5}), 0.0); },
              ThrowsMessage<std::invalid_argument>(ContainsRegex("^DiscreteStateSpace 'h': period = 0 must be > 0$")));
}

}  // namespace
}  // namespace rled
