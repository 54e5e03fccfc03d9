#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// Samples its input every `period` seconds from `offset` and holds it: at
/// t_k = offset + k·period the discrete state x_d becomes u(t_k), and y = x_d.
/// Because y depends on the state only, a ZeroOrderHold breaks an algebraic loop (a
/// sampled controller in feedback with its plant).
///
///              ┌─────────────────┐
///   u   ───▶   │  ZeroOrderHold  │ ───▶ y     (depends on state only)
///              │  state: x_d     │
///              └─────────────────┘
///
/// Before the first sample (and as the default state of every new context) the held
/// value is the initial value: zero, or the one given to the constructor; per context,
/// SetHeldValue() changes it.
///
/// Timing: the Simulator applies the sample due at t_k at the start of the step that
/// leaves t_k, after the publishes at t_k ran (as in Drake). So a logger at exactly t_k
/// records the value held before the sample, and a run ending at t_k does not take it.
class ZeroOrderHold final : public LeafSystem {
 public:
  /// `period` > 0 and finite, `offset` >= 0 and finite, `size` >= 1; held value 0.
  ZeroOrderHold(std::string name, double period, int size, double offset = 0.0);
  /// Holds `initial_value` (finite, size >= 1) until the first sample.
  ZeroOrderHold(std::string name, double period, Eigen::VectorXd initial_value, double offset = 0.0);

  double period() const { return period_; }
  double offset() const { return offset_; }

  /// The value held in `context` (this block's own context).
  Eigen::Map<const Eigen::VectorXd> GetHeldValue(const Context& context) const;
  /// Replaces the value held in `context`; its size must match.
  void SetHeldValue(Context* context, const Eigen::Ref<const Eigen::VectorXd>& value) const;

 private:
  void Declare(const Eigen::VectorXd& initial_value);

  double period_;
  double offset_;
  const InputPort* u_ = nullptr;
};

}  // namespace rled
