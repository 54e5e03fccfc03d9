#include "rled/systems/trajectories/quintic_time_law.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rled::trajectories {
namespace {

using ::testing::MatchesRegex;
using ::testing::ThrowsMessage;

// Values by hand from σ = 10τ³ − 15τ⁴ + 6τ⁵, σ' = 30τ²(1 − τ)², σ'' = 60τ(1 − τ)(1 − 2τ),
// σ''' = 60 − 360τ + 360τ², and d/dt = (1/T) d/dτ. All are dyadic rationals for T = 2,
// so the comparisons are exact up to one rounding.
TEST(QuinticTimeLaw, ValuesAndDerivativesAtStartMiddleAndEnd) {
  const QuinticTimeLaw law(2.0);
  EXPECT_EQ(law.duration(), 2.0);

  const TimeLawSample start = law.Evaluate(0.0);
  EXPECT_EQ(start.value, 0.0);
  EXPECT_EQ(start.first, 0.0);
  EXPECT_EQ(start.second, 0.0);
  EXPECT_DOUBLE_EQ(start.third, 60.0 / 8.0);  // σ'''(0) = 60, / T³

  const TimeLawSample middle = law.Evaluate(1.0);  // τ = 0.5
  EXPECT_DOUBLE_EQ(middle.value, 0.5);             // 10/8 − 15/16 + 6/32
  EXPECT_DOUBLE_EQ(middle.first, 1.875 / 2.0);     // 30 · 1/4 · 1/4 = 1.875, / T
  EXPECT_NEAR(middle.second, 0.0, 1e-15);          // 60 · ½ · ½ · 0
  EXPECT_DOUBLE_EQ(middle.third, -30.0 / 8.0);     // 60 − 180 + 90 = −30, / T³

  const TimeLawSample end = law.Evaluate(2.0);
  EXPECT_EQ(end.value, 1.0);  // exactly: the next segment starts from here
  EXPECT_EQ(end.first, 0.0);
  EXPECT_EQ(end.second, 0.0);
  EXPECT_DOUBLE_EQ(end.third, 60.0 / 8.0);  // 60 − 360 + 360
}

TEST(QuinticTimeLaw, QuarterPointByHand) {
  // τ = 1/4: σ = 10/64 − 15/256 + 6/1024 = 0.103515625, σ' = 30 · 1/16 · 9/16 = 1.0546875,
  // σ'' = 60 · 1/4 · 3/4 · 1/2 = 5.625, σ''' = 60 − 90 + 22.5 = −7.5.
  const TimeLawSample s = QuinticTimeLaw::EvaluateNormalized(0.25);
  EXPECT_DOUBLE_EQ(s.value, 0.103515625);
  EXPECT_DOUBLE_EQ(s.first, 1.0546875);
  EXPECT_DOUBLE_EQ(s.second, 5.625);
  EXPECT_DOUBLE_EQ(s.third, -7.5);
  // With T = 4 at t = 1 (τ = 1/4): divided by T, T², T³.
  const TimeLawSample t = QuinticTimeLaw(4.0).Evaluate(1.0);
  EXPECT_DOUBLE_EQ(t.value, 0.103515625);
  EXPECT_DOUBLE_EQ(t.first, 1.0546875 / 4.0);
  EXPECT_DOUBLE_EQ(t.second, 5.625 / 16.0);
  EXPECT_DOUBLE_EQ(t.third, -7.5 / 64.0);
}

TEST(QuinticTimeLaw, IsSymmetricAboutTheMiddle) {
  // σ(τ) + σ(1 − τ) = 1: the law spends as long accelerating as braking.
  for (double tau = 0.0; tau <= 1.0; tau += 0.0625) {
    EXPECT_NEAR(QuinticTimeLaw::EvaluateNormalized(tau).value + QuinticTimeLaw::EvaluateNormalized(1.0 - tau).value,
                1.0, 1e-15)
        << "tau = " << tau;
  }
}

TEST(QuinticTimeLaw, DerivativesMatchCentralDifferences) {
  // Central differences with h = 1e-4 s: truncation h²/6 · |σ⁽ⁿ⁺³⁾| ≤ 1e-8/6 · 720/T⁵ ≈ 2.5e-8
  // for T = 3 (σ⁽⁵⁾ = 720/T⁵ is the largest), rounding ≤ 1e-16/h = 1e-12.
  const QuinticTimeLaw law(3.0);
  const double h = 1e-4;
  for (double t = 0.01; t < 3.0; t += 0.1) {
    const TimeLawSample plus = law.Evaluate(t + h);
    const TimeLawSample minus = law.Evaluate(t - h);
    const TimeLawSample s = law.Evaluate(t);
    EXPECT_NEAR(s.first, (plus.value - minus.value) / (2 * h), 1e-7) << "t = " << t;
    EXPECT_NEAR(s.second, (plus.first - minus.first) / (2 * h), 1e-7) << "t = " << t;
    EXPECT_NEAR(s.third, (plus.second - minus.second) / (2 * h), 1e-7) << "t = " << t;
  }
}

TEST(QuinticTimeLaw, RestsOutsideItsInterval) {
  const QuinticTimeLaw law(1.5);
  const TimeLawSample before = law.Evaluate(-0.1);
  EXPECT_EQ(before.value, 0.0);
  EXPECT_EQ(before.first, 0.0);
  EXPECT_EQ(before.second, 0.0);
  EXPECT_EQ(before.third, 0.0);
  const TimeLawSample after = law.Evaluate(1.6);
  EXPECT_EQ(after.value, 1.0);
  EXPECT_EQ(after.first, 0.0);
  EXPECT_EQ(after.second, 0.0);
  EXPECT_EQ(after.third, 0.0);
}

TEST(QuinticTimeLaw, RejectsANonPositiveOrNonFiniteDuration) {
  const char* pattern = "QuinticTimeLaw: duration = .* s must be finite and > 0";
  EXPECT_THAT([] { QuinticTimeLaw(0.0); }, ThrowsMessage<std::invalid_argument>(MatchesRegex(
                                               "QuinticTimeLaw: duration = 0 s must be finite and > 0")));
  EXPECT_THAT([] { QuinticTimeLaw(-1.5); }, ThrowsMessage<std::invalid_argument>(MatchesRegex(
                                                "QuinticTimeLaw: duration = -1.5 s must .*")));
  EXPECT_THAT([] { QuinticTimeLaw(std::numeric_limits<double>::quiet_NaN()); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex(pattern)));
  EXPECT_THAT([] { QuinticTimeLaw(std::numeric_limits<double>::infinity()); },
              ThrowsMessage<std::invalid_argument>(MatchesRegex("QuinticTimeLaw: duration = inf s .*")));
}

}  // namespace
}  // namespace rled::trajectories
