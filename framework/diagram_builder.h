#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/framework/diagram.h"

namespace hpomdp {

/// Collects systems and their connections, checks the wiring and builds a
/// Diagram. Wiring mistakes throw std::logic_error naming systems and ports.
class DiagramBuilder {
 public:
  DiagramBuilder() = default;
  DiagramBuilder(const DiagramBuilder&) = delete;
  DiagramBuilder& operator=(const DiagramBuilder&) = delete;
  ~DiagramBuilder();

  /// Takes ownership; returns the system for wiring. A system without a name
  /// gets "<index>_system"-style default "system<k>".
  template <class S>
  S* AddSystem(std::unique_ptr<S> system) {
    S* raw = system.get();
    AddSystemImpl(std::unique_ptr<System>(std::move(system)));
    return raw;
  }
  template <class S, typename... Args>
  S* AddNamedSystem(std::string name, Args&&... args) {
    auto system = std::make_unique<S>(std::forward<Args>(args)...);
    system->set_name(std::move(name));
    return AddSystem(std::move(system));
  }

  /// Connects an output port to an input port of systems in this builder.
  void Connect(const OutputPort& source, const InputPort& destination);
  /// Connects the only output of `source` to the only input of `destination`.
  void Connect(const System& source, const System& destination);

  /// Makes `input` an input of the diagram; returns the diagram port index.
  int ExportInput(const InputPort& input, std::string name = "");
  /// Feeds an already exported diagram input to another subsystem input too.
  void ConnectInput(int diagram_input, const InputPort& input);
  int ExportOutput(const OutputPort& output, std::string name = "");

  bool IsConnectedOrExported(const InputPort& input) const;

  /// Checks the wiring (algebraic loops) and builds. The builder is spent.
  std::unique_ptr<Diagram> Build(std::string name = "diagram");

 private:
  void AddSystemImpl(std::unique_ptr<System> system);
  int IndexOf(const System& system, const char* what) const;
  void CheckNotBuilt() const;
  void CheckInputFree(const InputPort& input) const;
  void ThrowIfAlgebraicLoop(const Diagram& diagram) const;

  bool built_ = false;
  std::vector<std::unique_ptr<System>> systems_;
  std::map<std::pair<int, int>, std::pair<int, int>> connections_;  // (sys,in) <- (sys,out)
  std::map<std::pair<int, int>, int> input_exports_;                // (sys,in) <- diagram in
  std::vector<std::string> exported_input_names_;
  std::vector<std::pair<int, int>> exported_outputs_;
  std::vector<std::string> exported_output_names_;
};

}  // namespace hpomdp
