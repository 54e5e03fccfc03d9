#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// The sum of n vector inputs of equal size, optionally signed as a summing junction:
/// y = Σ s_i u_i with s_i ∈ {+1, −1}.
///
///              ┌─────────┐
///   u0  ───▶   │         │
///   ...        │  Adder  │ ───▶ y     (direct feedthrough from every input)
///   u{n-1} ─▶  │         │
///              └─────────┘
///
/// @code
/// Adder sum("sum", 3, 6);                  // y = u0 + u1 + u2
/// Adder error("e", {+1, -1}, 6);           // y = u0 - u1
/// Adder error2("e", "+-", 6);              // the same, as Simulink writes it
/// @endcode
class Adder final : public LeafSystem {
 public:
  /// y = u0 + ... + u{n-1}; `num_inputs` >= 1, `size` >= 1.
  Adder(std::string name, int num_inputs, int size);
  /// y = Σ signs[i] u_i; every sign +1 or −1 (a weighted sum is a Gain before an Adder).
  Adder(std::string name, std::vector<double> signs, int size);
  /// Signs as a string of '+' and '-', one per input, e.g. "+-" for u0 − u1.
  Adder(std::string name, std::string_view signs, int size);

  int num_inputs() const { return static_cast<int>(signs_.size()); }
  const std::vector<double>& signs() const { return signs_; }

 private:
  void Declare(int size);

  std::vector<double> signs_;
  std::vector<const InputPort*> inputs_;
};

}  // namespace rled
