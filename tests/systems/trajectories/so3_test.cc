#include "rled/systems/trajectories/so3.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rled::trajectories::so3 {
namespace {

using ::testing::MatchesRegex;
using ::testing::ThrowsMessage;
constexpr double kPi = std::numbers::pi;

// Independent truth: Eigen's AngleAxis (a different implementation of Rodrigues).
Eigen::Matrix3d AngleAxis(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Eigen::Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

TEST(So3, HatIsTheCrossProductAndVeeInvertsIt) {
  const Eigen::Vector3d w(0.3, -1.2, 2.5);
  const Eigen::Vector3d x(-0.7, 0.1, 0.4);
  EXPECT_TRUE((Hat(w) * x).isApprox(w.cross(x), 1e-15));
  EXPECT_TRUE((Hat(w) + Hat(w).transpose()).isZero(0.0));
  EXPECT_EQ(Vee(Hat(w)), w);
  // Vee takes the skew part: a symmetric addition does not change it.
  Eigen::Matrix3d symmetric;
  symmetric << 1, 2, 3, 2, 5, 6, 3, 6, 9;
  EXPECT_TRUE(Vee(Hat(w) + symmetric).isApprox(w, 1e-15));
}

TEST(So3, ExpOfAQuarterTurnAboutZ) {
  Eigen::Matrix3d expected;
  expected << 0, -1, 0,
              1, 0, 0,
              0, 0, 1;
  EXPECT_TRUE(Exp(Eigen::Vector3d(0, 0, kPi / 2)).isApprox(expected, 1e-15));
  EXPECT_EQ(Exp(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity());
}

TEST(So3, ExpMatchesEigenAngleAxisOnRandomRotations) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);  // beyond ±π too
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d k = RandomUnit(rng);
    const double theta = angle(rng);
    EXPECT_TRUE(Exp(theta * k).isApprox(AngleAxis(theta, k), 1e-14)) << "theta = " << theta;
  }
}

TEST(So3, LogInvertsExpOnRandomRotations) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d w = angle(rng) * RandomUnit(rng);
    const Eigen::Matrix3d R = AngleAxis(w.norm(), w);
    EXPECT_LT((Log(R) - w).norm(), 1e-13) << "w = " << w.transpose();
    EXPECT_LT((Exp(Log(R)) - R).norm(), 1e-14);
  }
}

TEST(So3, LogIsAccurateForTinyAngles) {
  // Relative accuracy: the rotation vector of a 1e-12 rad rotation is still found to ~1e-15
  // of itself (acos of the trace alone would give 0 below ~1e-8 rad).
  std::mt19937 rng(3);
  for (double theta : {1e-3, 1e-5, 1e-7, 1e-9, 1e-12, 1e-200}) {
    const Eigen::Vector3d w = theta * RandomUnit(rng);
    const Eigen::Matrix3d R = Exp(w);
    EXPECT_LE((Log(R) - w).norm(), 1e-14 * theta) << "theta = " << theta;
    EXPECT_TRUE(R.isApprox(AngleAxis(theta, w), 1e-15)) << "theta = " << theta;
  }
  EXPECT_EQ(Log(Eigen::Matrix3d::Identity()), Eigen::Vector3d::Zero());
}

TEST(So3, LogIsAccurateNearPi) {
  // Near π the skew part sin θ k vanishes; the axis comes from the symmetric part.
  std::mt19937 rng(5);
  for (double gap : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) {
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d w = (kPi - gap) * RandomUnit(rng);
      const Eigen::Matrix3d R = AngleAxis(w.norm(), w);
      EXPECT_LT((Log(R) - w).norm(), 1e-13) << "pi - theta = " << gap << ", w = " << w.transpose();
    }
  }
}

TEST(So3, LogAtExactlyPiGivesEitherSignOfTheAxis) {
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d k = RandomUnit(rng);
    const Eigen::Matrix3d R = AngleAxis(kPi, k);
    const Eigen::Vector3d w = Log(R);
    EXPECT_NEAR(w.norm(), kPi, 1e-14);
    EXPECT_LT(std::min((w - kPi * k).norm(), (w + kPi * k).norm()), 1e-13) << "k = " << k.transpose();
    EXPECT_LT((Exp(w) - R).norm(), 1e-14);
  }
  // Half turns about the base axes, where R is diagonal.
  EXPECT_LT((Log(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).cwiseAbs() -
             Eigen::Vector3d(kPi, 0, 0)).norm(), 1e-15);
}

TEST(So3, LogRejectsMatricesThatAreNotRotations) {
  EXPECT_THAT([] { Log(2.0 * Eigen::Matrix3d::Identity()); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("so3::Log: R is not a rotation: ‖RᵀR − I‖ = 5.19615 > 1e-09")));
  EXPECT_THAT([] { Log(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("so3::Log: R is not a rotation: its determinant is -1 \\(a reflection\\)")));
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { Log(nan); }, ThrowsMessage<std::invalid_argument>(
                                     MatchesRegex("so3::Log: R is not a rotation: it has a non-finite entry(.|\n)*")));
  // A hand-typed rotation with 4-digit entries is 1e-5 off orthonormal.
  Eigen::Matrix3d rounded;
  rounded << 1, 0, 0, 0, 0.866, -0.5, 0, 0.5, 0.866;
  EXPECT_THROW(Log(rounded), std::invalid_argument);
  EXPECT_NO_THROW(Log(rounded, 1e-3));
}

TEST(So3, CheckRotationPrefixesTheCallersName) {
  EXPECT_THAT([] { CheckRotation(Eigen::Matrix3d::Zero(), "segment 3 (Hold): rotation"); },
              ThrowsMessage<std::invalid_argument>(
                  MatchesRegex("segment 3 \\(Hold\\): rotation is not a rotation: ‖RᵀR − I‖ = 1.73205 > 1e-09")));
  EXPECT_NO_THROW(CheckRotation(AngleAxis(1.0, Eigen::Vector3d(1, 2, 3)), "R"));
  EXPECT_NEAR(OrthonormalityError(Eigen::Matrix3d::Zero()), std::sqrt(3.0), 1e-15);
}

}  // namespace
}  // namespace rled::trajectories::so3
