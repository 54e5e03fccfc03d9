#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace rled {

class Context;
class System;

/// What an output port's value depends on. The builder uses it to find direct
/// feedthrough: an output that depends on no input breaks an algebraic loop.
class PortDependencies {
 public:
  /// Depends on time, state and parameters only: no direct feedthrough.
  static PortDependencies StateOnly() { return PortDependencies(false, {}); }
  /// Depends on every input (the safe default).
  static PortDependencies AllInputs() { return PortDependencies(true, {}); }
  /// Depends on the listed inputs (by index) and on time and state.
  static PortDependencies OnInputs(std::vector<int> inputs) {
    return PortDependencies(false, std::move(inputs));
  }

  bool all_inputs() const { return all_inputs_; }
  const std::vector<int>& inputs() const { return inputs_; }

 private:
  PortDependencies(bool all, std::vector<int> inputs) : all_inputs_(all), inputs_(std::move(inputs)) {}
  bool all_inputs_;
  std::vector<int> inputs_;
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
