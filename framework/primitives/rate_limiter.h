#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// A sampled slew-rate limit: every `period` T from `offset`, at t_k = offset + k·T,
///   x_k = x_{k-1} + clamp(u(t_k) - x_{k-1}, -falling_rate·T, rising_rate·T)
/// per element, and y = x held between samples. An input within the limits of the held
/// value is taken exactly (y = u at the sample, not x + (u - x) rounded). Because y
/// depends on the state only, a RateLimiter breaks an algebraic loop, as ZeroOrderHold.
///
///              ┌───────────────┐
///   u   ───▶   │  RateLimiter  │ ───▶ y     (depends on state only)
///              │  state: x     │
///              └───────────────┘
///
/// The initial value (zero, or the one given) is the default state; the sample timing is
/// ZeroOrderHold's (a sample due at t_k is applied after the publishes at t_k). A NaN
/// input becomes the held value, so that the simulator reports it.
class RateLimiter final : public LeafSystem {
 public:
  /// Rates in units of u per second, one per element, each finite and > 0, of the size of
  /// `initial_value` (finite, size >= 1); `period` > 0 and `offset` >= 0, finite.
  /// Otherwise std::invalid_argument naming the block and the parameter.
  RateLimiter(std::string name, double period, Eigen::VectorXd rising_rate, Eigen::VectorXd falling_rate,
              Eigen::VectorXd initial_value, double offset = 0.0);
  /// The same rates on each of `size` elements; initial value zero.
  RateLimiter(std::string name, double period, double rising_rate, double falling_rate, int size = 1,
              double offset = 0.0);

  double period() const { return period_; }
  double offset() const { return offset_; }
  const Eigen::VectorXd& rising_rate() const { return rising_rate_; }
  const Eigen::VectorXd& falling_rate() const { return falling_rate_; }

 private:
  void Declare(const Eigen::VectorXd& initial_value);

  double period_;
  double offset_;
  Eigen::VectorXd rising_rate_;
  Eigen::VectorXd falling_rate_;
  Eigen::VectorXd max_rise_;  // rising_rate · T, the largest increase per sample
  Eigen::VectorXd max_fall_;  // falling_rate · T, the largest decrease per sample
  const InputPort* u_ = nullptr;
};

}  // namespace rled
