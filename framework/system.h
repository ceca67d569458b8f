#pragma once

#include <Eigen/Dense>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "hpomdp/framework/abstract_value.h"
#include "hpomdp/framework/context.h"
#include "hpomdp/framework/input_port.h"
#include "hpomdp/framework/output_port.h"

namespace hpomdp {

class Diagram;

/// The base of every block: a named thing with input and output ports that
/// makes its own Context. Systems hold no mutable state: everything that
/// changes lives in the Context, so one system can serve many simulations
/// at once. Systems are not copyable.
class System {
 public:
  virtual ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& get_name() const { return name_; }
  void set_name(std::string name);
  /// "::outer_diagram::inner_diagram::name".
  std::string GetSystemPathname() const;
  /// The diagram this system was built into, or null.
  const Diagram* get_parent() const { return parent_; }

  int num_input_ports() const { return static_cast<int>(input_ports_.size()); }
  int num_output_ports() const { return static_cast<int>(output_ports_.size()); }
  const InputPort& get_input_port(int index) const;
  const OutputPort& get_output_port(int index) const;
  /// The only input (output) port; throws if there is not exactly one.
  const InputPort& get_input_port() const;
  const OutputPort& get_output_port() const;
  const InputPort& GetInputPort(std::string_view name) const;
  const OutputPort& GetOutputPort(std::string_view name) const;
  bool HasInputPort(std::string_view name) const;
  bool HasOutputPort(std::string_view name) const;

  virtual std::unique_ptr<Context> CreateDefaultContext() const = 0;

  /// True if output `output` may depend directly (in the same instant) on
  /// input `input`. Used to find algebraic loops.
  virtual bool HasDirectFeedthrough(int input, int output) const = 0;

  /// Graphviz DOT of this system and, for a diagram, its wiring.
  std::string GetGraphvizString() const;

  /// Throws std::logic_error unless `context` was made by this system.
  void ValidateContext(const Context& context) const;

 protected:
  System() = default;

  InputPort& AddInputPort(std::string name, PortDataType type, int size,
                          std::unique_ptr<AbstractValue> model);
  OutputPort& AddOutputPort(std::string name, PortDataType type, int size,
                            std::unique_ptr<AbstractValue> model);

  /// The (cached) value of output port `index` in `context`.
  virtual const AbstractValue& DoEvalOutput(const Context& context, int index) const = 0;

  /// The value reaching input port `index` of this system in `context`, or
  /// null when nothing is connected and no value is fixed.
  const AbstractValue* EvalInputValue(const Context& context, int index) const;

  /// Writes this system's nodes (and, for a diagram, edges) in DOT.
  virtual void DoWriteGraphviz(std::ostream& out, const std::string& id) const;
  static std::string DotId(const System& system);

  /// Sizes a context for this system's ports (called by CreateDefaultContext).
  void InitializeContextPorts(Context* context) const;
  static Context* NewContext(const System* system);

 private:
  friend class Diagram;
  friend class DiagramBuilder;
  friend class InputPort;
  friend class OutputPort;

  void CheckUniquePortName(const std::string& name, bool input) const;

  std::string name_;
  const Diagram* parent_ = nullptr;
  std::vector<std::unique_ptr<InputPort>> input_ports_;
  std::vector<std::unique_ptr<OutputPort>> output_ports_;
};

}  // namespace hpomdp
