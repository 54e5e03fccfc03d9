#include "rled/systems/manipulator/sin_cos.h"

#include <cmath>
#include <random>

#include <Eigen/Core>  // before the unsupported module, which assumes it
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

namespace rled::manipulator {
namespace {

// Against the C library over the range of joint angles and beyond; within 2 ulp of 1.
TEST(SinCosTest, MatchesTheLibraryToAFewUlp) {
  std::mt19937 rng(101);
  for (double range : {1.0, 10.0, 1000.0, 1e5, 1e7}) {
    std::uniform_real_distribution<double> uniform(-range, range);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
      const double x = uniform(rng);
      double s, c;
      internal::SinCos(x, s, c);
      worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
    EXPECT_LT(worst, 4.5e-16) << "range " << range;
  }
  double s, c;
  for (double x : {0.0, -0.0, M_PI / 4, M_PI / 2, M_PI, -M_PI, 3 * M_PI / 2, 1e-300}) {
    internal::SinCos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 2.3e-16) << x;
    EXPECT_NEAR(c, std::cos(x), 2.3e-16) << x;
  }
}

// SinCosArray (two lanes at a time with SSE2) is bit for bit SinCos, for every count,
// for large angles (library fallback) and for −0.
TEST(SinCosTest, ArrayFormIsBitForBitTheScalarForm) {
  std::mt19937 rng(102);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  for (int n = 1; n <= 12; ++n) {
    for (int trial = 0; trial < 2000; ++trial) {
      double x[12], s[12], c[12];
      for (int i = 0; i < n; ++i) x[i] = uniform(rng) * (trial % 7 == 0 ? 1e6 : 1.0);
      if (trial == 1) x[0] = -0.0;
      internal::SinCosArray(x, n, s, c);
      for (int i = 0; i < n; ++i) {
        double s0, c0;
        internal::SinCos(x[i], s0, c0);
        EXPECT_EQ(std::signbit(s[i]), std::signbit(s0)) << x[i];
        EXPECT_EQ(s[i], s0) << "x = " << x[i] << ", n = " << n;
        EXPECT_EQ(c[i], c0) << "x = " << x[i] << ", n = " << n;
      }
    }
  }
}

// An AutoDiffScalar over double takes SinCosDouble for its value (bit for bit the double
// result) and cos x · x', −sin x · x' for its derivatives; nested AutoDiff keeps Eigen's.
TEST(SinCosTest, AutoDiffOverDoubleUsesTheSameValuesAndExactDerivatives) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2, 1>>;
  static_assert(internal::AutoDiffOfDouble<AD>);
  static_assert(!internal::AutoDiffOfDouble<double>);
  std::mt19937 rng(103);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double value = uniform(rng);
    const AD x(value, Eigen::Vector2d(uniform(rng), uniform(rng)));
    AD s, c;
    internal::SinCos(x, s, c);
    double s0, c0;
    internal::SinCos(value, s0, c0);
    EXPECT_EQ(s.value(), s0);
    EXPECT_EQ(c.value(), c0);
    const AD s_eigen = sin(x), c_eigen = cos(x);
    EXPECT_LT((s.derivatives() - s_eigen.derivatives()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((c.derivatives() - c_eigen.derivatives()).cwiseAbs().maxCoeff(), 1e-14);
  }
  using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<AD, 1, 1>>;
  static_assert(!internal::AutoDiffOfDouble<Nested>);
}

}  // namespace
}  // namespace rled::manipulator
