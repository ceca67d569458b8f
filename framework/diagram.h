#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/framework/system.h"

namespace hpomdp {

class LeafSystem;

/// A system made of subsystems wired together by a DiagramBuilder. Its
/// context is the tree of its subsystems' contexts.
class Diagram final : public System {
 public:
  ~Diagram() override;

  std::unique_ptr<Context> CreateDefaultContext() const override;
  bool HasDirectFeedthrough(int input, int output) const override;

  int num_subsystems() const { return static_cast<int>(subsystems_.size()); }
  const System& get_subsystem(int index) const { return *subsystems_.at(index); }
  /// Throws naming the diagram if no subsystem has this name.
  const System& GetSubsystemByName(std::string_view name) const;
  /// The subsystem's index, or -1.
  int GetSubsystemIndex(const System& subsystem) const;

  /// The context of `subsystem` (a direct or nested subsystem) within the
  /// context `context` of this diagram.
  const Context& GetSubsystemContext(const System& subsystem, const Context& context) const;
  Context& GetMutableSubsystemContext(const System& subsystem, Context* context) const;

  /// Every leaf system with its context, depth first, in subsystem order.
  void GetLeafSystems(Context* context,
                      std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const;

 protected:
  const AbstractValue& DoEvalOutput(const Context& context, int index) const override;
  void DoWriteGraphviz(std::ostream& out, const std::string& id) const override;

 private:
  friend class DiagramBuilder;
  friend class System;

  // Where a subsystem's input port gets its value.
  struct InputSource {
    enum Kind { kNone, kOutput, kExportedInput } kind = kNone;
    int system = -1;  // kOutput: source subsystem
    int port = -1;    // kOutput: its output port; kExportedInput: diagram input
  };
  struct PortLocator {
    int system;
    int port;
  };

  Diagram() = default;
  const AbstractValue* EvalSubsystemInput(const Context& context, int subsystem, int port) const;
  const Context* FindSubsystemContext(const System& subsystem, const Context& context) const;

  std::vector<std::unique_ptr<System>> subsystems_;
  std::vector<std::vector<InputSource>> input_sources_;    // [subsystem][input port]
  std::vector<std::vector<PortLocator>> exported_inputs_;  // [diagram input] -> fan-out
  std::vector<PortLocator> exported_outputs_;              // [diagram output]
};

}  // namespace hpomdp
