#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"
#include "rled/framework/primitives/port_spec.h"

namespace rled {

/// Splits its input into consecutive segments, [y0; y1; ...] = u.
///
///              ┌─────────────────┐
///              │                 │ ───▶ y0
///   u   ───▶   │  Demultiplexer  │      ...     (each output: direct feedthrough)
///              │                 │ ───▶ y{n-1}
///              └─────────────────┘
///
/// Outputs are y0, y1, ... or named by the user:
/// @code
/// Demultiplexer split("split", {{"q", 6}, {"qdot", 6}});  // u of size 12
/// @endcode
class Demultiplexer final : public LeafSystem {
 public:
  /// Outputs "y0".."y{n-1}" of the given sizes (each >= 1, at least one output).
  Demultiplexer(std::string name, std::vector<int> output_sizes);
  /// Outputs named and sized by `outputs` (names non-empty and unique).
  Demultiplexer(std::string name, std::vector<PortSpec> outputs);

  /// Where output `i` starts in u.
  int output_offset(int i) const { return offsets_.at(static_cast<std::size_t>(i)); }

 private:
  const InputPort* u_ = nullptr;
  std::vector<int> offsets_;
};

}  // namespace rled
