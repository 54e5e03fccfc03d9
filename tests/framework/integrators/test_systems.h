#pragma once

// Small LeafSystems with known solutions, shared by the integrator tests.

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "rled/framework/context.h"
#include "rled/framework/leaf_system.h"
#include "rled/tests/framework/test_systems.h"

namespace rled::test {

/// x' = −k x is rled::testing::Decay (tests/framework/test_systems.h).
using rled::testing::Decay;

/// q'' = −ω² q as (q, v), q(0) = 1, v(0) = 0: q = cos ωt, v = −ω sin ωt.
class HarmonicOscillator final : public LeafSystem {
 public:
  explicit HarmonicOscillator(double omega) : LeafSystem("oscillator"), omega_(omega) {
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0), {"q", "v"});
  }
  Eigen::Vector2d Exact(double t) const {
    return {std::cos(omega_ * t), -omega_ * std::sin(omega_ * t)};
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const auto x = c.get_continuous_state();
    xdot[0] = x[1];
    xdot[1] = -omega_ * omega_ * x[0];
  }
  double omega_;
};

/// x' = x², x(0) = 1: x(t) = 1/(1 − t), which blows up at t = 1.
class FiniteTimeBlowUp final : public LeafSystem {
 public:
  FiniteTimeBlowUp() : LeafSystem("blowup") {
    DeclareContinuousState(Eigen::VectorXd::Ones(1), {"x"});
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const double x = c.get_continuous_state()[0];
    xdot[0] = x * x;
  }
};

/// Robertson's chemical kinetics (Hairer & Wanner II, §IV.1), the classic stiff test:
///   y1' = −0.04 y1 + 1e4 y2 y3
///   y2' =  0.04 y1 − 1e4 y2 y3 − 3e7 y2²
///   y3' =  3e7 y2²,                 y(0) = (1, 0, 0).
class Robertson final : public LeafSystem {
 public:
  Robertson() : LeafSystem("robertson") {
    DeclareContinuousState(Eigen::Vector3d(1.0, 0.0, 0.0), {"y1", "y2", "y3"});
  }
  static void Rhs(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
  }
  static void Jacobian(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                       Eigen::Ref<Eigen::MatrixXd> J) {
    J << -0.04, 1e4 * y[2], 1e4 * y[1],
         0.04, -1e4 * y[2] - 6e7 * y[1], -1e4 * y[1],
         0.0, 6e7 * y[1], 0.0;
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> ydot) const override {
    Rhs(c.get_continuous_state(), ydot);
  }
};

/// Van der Pol's oscillator in Liénard-free form, x'' − μ(1 − x²)x' + x = 0:
///   x' = v,  v' = μ(1 − x²)v − x,  (x, v)(0) = (2, 0).
/// Stiff for large μ; the period is about (3 − 2 ln 2) μ ≈ 1.614 μ.
class VanDerPol final : public LeafSystem {
 public:
  explicit VanDerPol(double mu) : LeafSystem("vdp"), mu_(mu) {
    DeclareContinuousState(Eigen::Vector2d(2.0, 0.0), {"x", "v"});
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const auto s = c.get_continuous_state();
    xdot[0] = s[1];
    xdot[1] = mu_ * (1.0 - s[0] * s[0]) * s[1] - s[0];
  }
  double mu_;
};

/// x' = −x, x(0) = 1, whose solution e^(−t) stays in (0, 1], but f is NaN where
/// |x| > bound: a region that only an overly long trial step reaches.
class DecayUndefinedBeyond final : public LeafSystem {
 public:
  explicit DecayUndefinedBeyond(double bound) : LeafSystem("undefined_beyond"), bound_(bound) {
    DeclareContinuousState(Eigen::VectorXd::Ones(1), {"x"});
  }
  /// How many evaluations returned NaN.
  long nan_evaluations() const { return nan_evaluations_; }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const double x = c.get_continuous_state()[0];
    if (std::abs(x) > bound_) {
      ++nan_evaluations_;
      xdot[0] = std::numeric_limits<double>::quiet_NaN();
    } else {
      xdot[0] = -x;
    }
  }
  double bound_;
  mutable long nan_evaluations_ = 0;  // a test probe; one context per system here
};

/// Calls `rhs` for its derivatives (e.g. to throw, or to count calls).
class FunctionSystem final : public LeafSystem {
 public:
  using Rhs = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> xdot)>;
  FunctionSystem(Eigen::VectorXd x0, Rhs rhs) : LeafSystem("function"), rhs_(std::move(rhs)) {
    DeclareContinuousState(x0);
  }

 private:
  void DoCalcTimeDerivatives(const Context& c, Eigen::Ref<Eigen::VectorXd> xdot) const override {
    rhs_(c.get_time(), c.get_continuous_state(), xdot);
  }
  Rhs rhs_;
};

}  // namespace rled::test
