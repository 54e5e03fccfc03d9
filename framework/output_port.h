#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace rled {

class Context;
class System;

/// What an output port's value depends on. The builder uses it to find direct
/// feedthrough: an output that depends on no input breaks an algebraic loop.
///
/// It is a contract, as a cache entry's prerequisites are in Drake: an output is a
/// function of what it declares and of the block's parameters (fixed at construction),
/// nothing else. A diagram relies on it: it computes an output that depends on the time
/// alone (TimeOnly(), or StateOnly() in a block with no state and no records) once per
/// time, and so each output of a stateless, record-free block whose declared inputs all
/// come from such outputs (docs/architecture.md). An output that reads anything else (a
/// device, a global) must live in a block with state or a record.
class PortDependencies {
 public:
  /// Depends on time, state and parameters only: no direct feedthrough.
  static PortDependencies StateOnly() { return PortDependencies(false, {}, false); }
  /// Depends on time and parameters only, although the block has state or records (a
  /// trajectory source that keeps its last sample in a record).
  static PortDependencies TimeOnly() { return PortDependencies(false, {}, true); }
  /// Depends on every input (the safe default).
  static PortDependencies AllInputs() { return PortDependencies(true, {}, false); }
  /// Depends on the listed inputs (by index) and on time and state.
  static PortDependencies OnInputs(std::vector<int> inputs) {
    return PortDependencies(false, std::move(inputs), false);
  }

  bool all_inputs() const { return all_inputs_; }
  const std::vector<int>& inputs() const { return inputs_; }
  bool time_only() const { return time_only_; }

 private:
  PortDependencies(bool all, std::vector<int> inputs, bool time_only)
      : all_inputs_(all), inputs_(std::move(inputs)), time_only_(time_only) {}
  bool all_inputs_;
  std::vector<int> inputs_;
  bool time_only_;
};

/// A named, fixed-size vector output of a System.
class OutputPort {
 public:
  OutputPort(const System* system, int index, std::string name, int size)
      : system_(system), index_(index), name_(std::move(name)), size_(size) {}

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  int size() const { return size_; }

  /// Computes the value into `out` (size() elements); allocates nothing.
  void Calc(const Context& context, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Convenience for tests and scripts: computes and returns the value (allocates).
  Eigen::VectorXd Eval(const Context& context) const;

  /// "output 'y' (0) of 'diagram/gain'", for error messages.
  std::string Describe() const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

}  // namespace rled
