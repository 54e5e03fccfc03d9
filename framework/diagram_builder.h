#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rled/framework/diagram.h"

namespace rled {

/// Collects systems and wires, checks them, and builds one Diagram.
///
/// @code
/// rled::DiagramBuilder builder("demo");
/// auto* plant = builder.AddSystem(std::make_unique<Pendulum>("plant"));
/// auto* pd = builder.AddSystem(std::make_unique<PdController>("pd", 20, 4));
/// builder.Connect(plant->GetOutputPort("state"), pd->GetInputPort("state"));
/// builder.Connect(pd->GetOutputPort("torque"), plant->GetInputPort("torque"));
/// builder.ExportOutput(plant->GetOutputPort("state"));
/// std::unique_ptr<rled::Diagram> diagram = builder.Build();
/// @endcode
///
/// Every mistake is a std::logic_error whose message names the systems, ports and
/// sizes involved: a size mismatch, an input connected twice, a port of a system not
/// in this builder, two systems with one name, an input left neither connected nor
/// exported, an algebraic loop (listing the whole cycle), Build() called twice.
class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram");
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;
  ~DiagramBuilder();

  /// Takes ownership of `system` and returns it, typed.
  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(std::move(system)));
    return raw;
  }
  /// Constructs an S from `args` and adds it.
  template <class S, class... Args>
  S* AddSystem(Args&&... args) {
    return AddSystem(std::make_unique<S>(std::forward<Args>(args)...));
  }

  /// Wires `source` to `destination`; their sizes must match.
  void Connect(const OutputPort& source, const InputPort& destination);
  /// Wires the only output of `source` to the only input of `destination`.
  void Connect(const System& source, const System& destination);

  /// Makes `input` an input of the diagram, named `name` (default: the port's name).
  /// Returns the diagram input's index.
  int ExportInput(const InputPort& input, std::string name = "");
  /// Feeds another subsystem input from the already exported diagram input `name`.
  void ConnectInput(const std::string& name, const InputPort& input);
  /// Makes `output` an output of the diagram, named `name` (default: the port's name).
  int ExportOutput(const OutputPort& output, std::string name = "");

  bool IsConnectedOrExported(const InputPort& input) const;
  int num_systems() const { return static_cast<int>(systems_.size()); }

  /// Checks the wiring, computes the evaluation order, and returns the diagram.
  /// A builder builds once.
  std::unique_ptr<Diagram> Build();

 private:
  void AddSystemImpl(std::unique_ptr<System> system);
  int IndexOf(const System& system, const char* operation) const;
  void ThrowIfBuilt(const char* operation) const;

  std::string name_;
  bool built_ = false;
  std::vector<std::unique_ptr<System>> systems_;
  // sources_[s][i]: where input i of system s reads.
  std::vector<std::vector<Diagram::InputSource>> sources_;
  std::vector<std::string> input_names_;
  std::vector<int> input_sizes_;
  std::vector<std::vector<std::pair<int, int>>> exported_inputs_;
  std::vector<std::string> output_names_;
  std::vector<Diagram::OutputNode> exported_outputs_;
};

}  // namespace rled
