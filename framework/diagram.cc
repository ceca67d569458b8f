#include "hpomdp/framework/diagram.h"

#include <functional>
#include <stdexcept>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

Diagram::~Diagram() = default;

std::unique_ptr<Context> Diagram::CreateDefaultContext() const {
  std::unique_ptr<Context> context(NewContext(this));
  InitializeContextPorts(context.get());
  for (const auto& subsystem : subsystems_) {
    context->AdoptChild(subsystem->CreateDefaultContext());
  }
  return context;
}

bool Diagram::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);
  get_output_port(output);
  // Depth-first search from the exported output back through feedthrough
  // subsystem paths to see whether the exported input is reached.
  std::vector<std::vector<char>> visited(subsystems_.size());
  for (size_t i = 0; i < subsystems_.size(); ++i) {
    visited[i].assign(subsystems_[i]->num_output_ports(), 0);
  }
  std::function<bool(int, int)> reaches = [&](int sys, int out) -> bool {
    if (visited[sys][out]) return false;
    visited[sys][out] = 1;
    const System& s = *subsystems_[sys];
    for (int u = 0; u < s.num_input_ports(); ++u) {
      if (!s.HasDirectFeedthrough(u, out)) continue;
      const InputSource& src = input_sources_[sys][u];
      if (src.kind == InputSource::kExportedInput && src.port == input) return true;
      if (src.kind == InputSource::kOutput && reaches(src.system, src.port)) return true;
    }
    return false;
  };
  const PortLocator& loc = exported_outputs_[output];
  return reaches(loc.system, loc.port);
}

const System& Diagram::GetSubsystemByName(std::string_view name) const {
  for (const auto& s : subsystems_) {
    if (s->get_name() == name) return *s;
  }
  throw std::logic_error("Diagram " + GetSystemPathname() + " has no subsystem named '" +
                         std::string(name) + "'");
}

int Diagram::GetSubsystemIndex(const System& subsystem) const {
  for (size_t i = 0; i < subsystems_.size(); ++i) {
    if (subsystems_[i].get() == &subsystem) return static_cast<int>(i);
  }
  return -1;
}

const Context* Diagram::FindSubsystemContext(const System& subsystem,
                                             const Context& context) const {
  for (size_t i = 0; i < subsystems_.size(); ++i) {
    const Context& child = context.get_subcontext(static_cast<int>(i));
    if (subsystems_[i].get() == &subsystem) return &child;
    if (const auto* inner = dynamic_cast<const Diagram*>(subsystems_[i].get())) {
      if (const Context* found = inner->FindSubsystemContext(subsystem, child)) return found;
    }
  }
  return nullptr;
}

const Context& Diagram::GetSubsystemContext(const System& subsystem, const Context& context) const {
  ValidateContext(context);
  const Context* found = FindSubsystemContext(subsystem, context);
  if (found == nullptr) {
    throw std::logic_error("System " + subsystem.GetSystemPathname() +
                           " is not a subsystem of diagram " + GetSystemPathname());
  }
  return *found;
}

Context& Diagram::GetMutableSubsystemContext(const System& subsystem, Context* context) const {
  return const_cast<Context&>(GetSubsystemContext(subsystem, *context));
}

void Diagram::GetLeafSystems(Context* context,
                             std::vector<std::pair<const LeafSystem*, Context*>>* leaves) const {
  ValidateContext(*context);
  for (size_t i = 0; i < subsystems_.size(); ++i) {
    Context& child = context->get_mutable_subcontext(static_cast<int>(i));
    if (const auto* inner = dynamic_cast<const Diagram*>(subsystems_[i].get())) {
      inner->GetLeafSystems(&child, leaves);
    } else {
      leaves->emplace_back(static_cast<const LeafSystem*>(subsystems_[i].get()), &child);
    }
  }
}

const AbstractValue& Diagram::DoEvalOutput(const Context& context, int index) const {
  const PortLocator& loc = exported_outputs_[index];
  return subsystems_[loc.system]->DoEvalOutput(context.get_subcontext(loc.system), loc.port);
}

const AbstractValue* Diagram::EvalSubsystemInput(const Context& context, int subsystem,
                                                 int port) const {
  const InputSource& src = input_sources_[subsystem][port];
  switch (src.kind) {
    case InputSource::kOutput:
      return &subsystems_[src.system]->DoEvalOutput(context.get_subcontext(src.system), src.port);
    case InputSource::kExportedInput:
      return EvalInputValue(context, src.port);
    case InputSource::kNone:
      break;
  }
  return nullptr;
}

void Diagram::DoWriteGraphviz(std::ostream& out, const std::string& id) const {
  out << "subgraph cluster_" << id << " {\n  label=\"" << get_name() << "\";\n";
  for (int i = 0; i < num_input_ports(); ++i) {
    out << id << "_u" << i << " [shape=cds, label=\"" << get_input_port(i).get_name() << "\"];\n";
  }
  for (int i = 0; i < num_output_ports(); ++i) {
    out << id << "_y" << i << " [shape=cds, label=\"" << get_output_port(i).get_name() << "\"];\n";
  }
  for (const auto& s : subsystems_) s->DoWriteGraphviz(out, DotId(*s));
  out << "}\n";
  // An edge's end: a leaf's record port, or a nested diagram's port node.
  auto output_end = [&](int sys, int port) {
    const System& s = *subsystems_[sys];
    if (dynamic_cast<const Diagram*>(&s)) return DotId(s) + "_y" + std::to_string(port);
    return DotId(s) + ":y" + std::to_string(port);
  };
  auto input_end = [&](int sys, int port) {
    const System& s = *subsystems_[sys];
    if (dynamic_cast<const Diagram*>(&s)) return DotId(s) + "_u" + std::to_string(port);
    return DotId(s) + ":u" + std::to_string(port);
  };
  for (size_t sys = 0; sys < subsystems_.size(); ++sys) {
    for (size_t u = 0; u < input_sources_[sys].size(); ++u) {
      const InputSource& src = input_sources_[sys][u];
      if (src.kind == InputSource::kOutput) {
        out << output_end(src.system, src.port) << " -> "
            << input_end(static_cast<int>(sys), static_cast<int>(u)) << ";\n";
      } else if (src.kind == InputSource::kExportedInput) {
        out << id << "_u" << src.port << " -> "
            << input_end(static_cast<int>(sys), static_cast<int>(u)) << ";\n";
      }
    }
  }
  for (size_t i = 0; i < exported_outputs_.size(); ++i) {
    out << output_end(exported_outputs_[i].system, exported_outputs_[i].port) << " -> " << id
        << "_y" << i << ";\n";
  }
}

}  // namespace hpomdp
