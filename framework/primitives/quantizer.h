#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// How a Quantizer maps u_i / q_i to a whole number of steps.
enum class QuantizerRounding {
  /// std::round: to the nearest step, halves away from zero. Odd-symmetric,
  /// Q(-u) = -Q(u), as a mid-tread DAC or ADC; ties to even would only matter for
  /// inputs exactly on a half step, which a real-valued signal almost never is.
  kNearest,
  /// std::floor: the whole steps passed, as an encoder counts edges (-0.5 counts reads -1).
  kFloor,
};

/// Element-wise quantization to a step q_i > 0: y_i = q_i · round(u_i / q_i) (or floor),
/// a DAC's voltage resolution or an encoder's count. Stateless.
///
///              ┌─────────────┐
///   u   ───▶   │  Quantizer  │ ───▶ y     (direct feedthrough)
///              └─────────────┘
///
/// No conversion to an integer is made, so a large |u_i| / q_i cannot overflow: beyond
/// 2^52 steps every double is already a whole number of steps and y_i = q_i · (u_i / q_i)
/// (within an ulp of u_i). ±infinity stays ±infinity, and a NaN input passes through as
/// NaN so that the simulator reports it (as Saturation does).
class Quantizer final : public LeafSystem {
 public:
  /// One step per element, each finite and > 0 (size >= 1); otherwise
  /// std::invalid_argument naming the block and the element.
  Quantizer(std::string name, Eigen::VectorXd step, QuantizerRounding rounding = QuantizerRounding::kNearest);
  /// The same `step` on each of `size` elements.
  Quantizer(std::string name, double step, int size = 1, QuantizerRounding rounding = QuantizerRounding::kNearest);

  const Eigen::VectorXd& step() const { return step_; }
  QuantizerRounding rounding() const { return rounding_; }

 private:
  void Declare();

  const InputPort* u_ = nullptr;
  Eigen::VectorXd step_;
  QuantizerRounding rounding_;
};

}  // namespace rled
