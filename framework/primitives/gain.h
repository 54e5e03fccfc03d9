#pragma once

#include <string>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"

namespace rled {

/// A static linear map, y = K u: a scalar gain (y = k u, element-wise) or a matrix
/// gain (input size K.cols(), output size K.rows()).
///
///              ┌──────────┐
///   u   ───▶   │   Gain   │ ───▶ y     (direct feedthrough)
///              └──────────┘
///
/// Gains sit in long chains inside every derivative evaluation, so the output is one
/// loop over the elements for a scalar gain (no matrix product) and one matrix-vector
/// product into the preallocated output for a matrix gain; neither allocates.
class Gain final : public LeafSystem {
 public:
  /// y = k u with u, y of `size` elements; `k` finite and `size` >= 1.
  Gain(std::string name, double k, int size);
  /// y = K u; K non-empty with finite elements.
  Gain(std::string name, Eigen::MatrixXd K);

  bool is_scalar() const { return is_scalar_; }
  /// The scalar gain; throws std::logic_error for a matrix gain.
  double k() const;
  /// The gain as a matrix (k I for a scalar gain).
  Eigen::MatrixXd K() const;

 private:
  const InputPort* u_ = nullptr;
  bool is_scalar_;
  double k_ = 0.0;
  Eigen::MatrixXd K_;
};

}  // namespace rled
