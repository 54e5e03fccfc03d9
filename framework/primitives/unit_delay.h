#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// Delays its sampled input by `delay` >= 1 sample periods: with samples at
/// t_j = offset + j·period, y on (t_j, t_{j+1}] is u(t_{j−delay}), and the initial
/// value before enough samples were taken. A ZeroOrderHold is the case delay = 0 (y on
/// (t_j, t_{j+1}] is u(t_j)), so UnitDelay(1) equals a ZeroOrderHold followed by one
/// more sample of delay (two holds in series).
///
///              ┌────────────────────────────────┐
///   u   ───▶   │  UnitDelay                     │ ───▶ y     (depends on state only)
///              │  state: s_0 … s_delay (size n) │
///              └────────────────────────────────┘
///
/// The discrete state is a shift register of delay + 1 slots of size n, oldest first:
/// the sample at t_j shifts it by one and stores u(t_j) in the newest slot, and y is the
/// oldest slot. It holds delay + 1 values and not delay because the Simulator applies the
/// sample due at t_j before the output on (t_j, t_{j+1}] is read (the timing of
/// ZeroOrderHold), so u(t_j) is already stored while u(t_{j−delay}) is still shown.
/// Because y depends on the state only, a UnitDelay breaks an algebraic loop.
class UnitDelay final : public LeafSystem {
 public:
  /// `delay` >= 1 samples of a size-`size` signal, `period` > 0 and finite, `offset` >= 0
  /// and finite; every slot starts at 0.
  UnitDelay(std::string name, int delay, double period, int size, double offset = 0.0);
  /// Every slot starts at `initial_value` (finite, size >= 1).
  UnitDelay(std::string name, int delay, double period, Eigen::VectorXd initial_value, double offset = 0.0);

  int delay() const { return delay_; }
  double period() const { return period_; }
  double offset() const { return offset_; }

 private:
  void Declare(const Eigen::VectorXd& initial_value);

  int delay_;
  double period_;
  double offset_;
  const InputPort* u_ = nullptr;
};

}  // namespace rled
