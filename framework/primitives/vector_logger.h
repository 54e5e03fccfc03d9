#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rled/framework/leaf_system.h"
#include "rled/framework/primitives/vector_log.h"

namespace rled {

class Diagram;

/// Records its input over a simulation: after every simulator step (`period` = 0) or
/// at t = k·period exactly (`period` > 0), it appends (t, u(t)) to a VectorLog.
///
///              ┌────────────────┐
///   u   ───▶   │  VectorLogger  │        (no outputs)
///              │  record: log   │
///              └────────────────┘
///
/// The log is a record of the context, not a member of the block: one diagram can run
/// several contexts at once (threads, a tuning study) and each keeps its own log.
/// @code
/// auto* logger = builder.AddSystem<rled::VectorLogger>("log", 6, 1e-3);
/// ...
/// rled::Simulator simulator(*diagram);
/// logger->FindMutableLog(*diagram, &simulator.get_mutable_context()).Reserve(5001);
/// simulator.AdvanceTo(5.0);
/// logger->FindLog(*diagram, simulator.get_context()).WriteCsv("q.csv");
/// @endcode
///
/// The log is never cleared by the framework: Clear() it (it keeps its room) before
/// running a context a second time.
class VectorLogger final : public LeafSystem {
 public:
  /// `size` >= 1, `period` >= 0 and finite; `column_names` as for VectorLog (empty:
  /// u0, u1, ...). Violations are std::invalid_argument naming the block.
  VectorLogger(std::string name, int size, double period = 0.0, std::vector<std::string> column_names = {});

  /// 0 for a sample after every step.
  double period() const { return period_; }

  /// The log in `logger_context`, this block's own context.
  const VectorLog& GetLog(const Context& logger_context) const;
  /// The same, to Reserve() or Clear() it.
  VectorLog& GetMutableLog(Context* logger_context) const;
  /// The log in `diagram_context`, a context of `diagram`, which contains this logger
  /// (directly or in a nested diagram).
  const VectorLog& FindLog(const Diagram& diagram, const Context& diagram_context) const;
  VectorLog& FindMutableLog(const Diagram& diagram, Context* diagram_context) const;

 private:
  void Log(const Context& context) const;
  const Context& FindContext(const Diagram& diagram, const Context& diagram_context) const;

  const InputPort* u_ = nullptr;
  double period_;
  int record_ = -1;
};

}  // namespace rled
