#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"
#include "rled/framework/primitives/port_spec.h"

namespace rled {

/// Concatenates its inputs into one vector, y = [u0; u1; ...].
///
///              ┌───────────────┐
///   u0  ───▶   │               │
///   ...        │  Multiplexer  │ ───▶ y     (direct feedthrough from every input)
///   u{n-1} ─▶  │               │
///              └───────────────┘
///
/// Inputs are u0, u1, ... or named by the user, e.g. the state of an arm:
/// @code
/// Multiplexer state("state", {{"q", 6}, {"qdot", 6}});   // y = [q; qdot], size 12
/// @endcode
class Multiplexer final : public LeafSystem {
 public:
  /// Inputs "u0".."u{n-1}" of the given sizes (each >= 1, at least one input).
  Multiplexer(std::string name, std::vector<int> input_sizes);
  /// Inputs named and sized by `inputs` (names non-empty and unique).
  Multiplexer(std::string name, std::vector<PortSpec> inputs);

  /// Where input `i` starts in y.
  int input_offset(int i) const { return offsets_.at(static_cast<std::size_t>(i)); }

 private:
  std::vector<const InputPort*> inputs_;
  std::vector<int> offsets_;
};

}  // namespace rled
