#include "hpomdp/framework/system.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "hpomdp/framework/diagram.h"

namespace hpomdp {

System::~System() = default;

void System::set_name(std::string name) {
  if (parent_ != nullptr) {
    throw std::logic_error("System::set_name: " + GetSystemPathname() +
                           " is already part of a diagram; name it before adding it");
  }
  name_ = std::move(name);
}

std::string System::GetSystemPathname() const {
  std::string prefix = parent_ != nullptr ? parent_->GetSystemPathname() : std::string();
  return prefix + "::" + (name_.empty() ? std::string("(unnamed)") : name_);
}

const InputPort& System::get_input_port(int index) const {
  if (index < 0 || index >= num_input_ports()) {
    throw std::out_of_range("System " + GetSystemPathname() + " has no input port " +
                            std::to_string(index) + " (it has " +
                            std::to_string(num_input_ports()) + ")");
  }
  return *input_ports_[index];
}

const OutputPort& System::get_output_port(int index) const {
  if (index < 0 || index >= num_output_ports()) {
    throw std::out_of_range("System " + GetSystemPathname() + " has no output port " +
                            std::to_string(index) + " (it has " +
                            std::to_string(num_output_ports()) + ")");
  }
  return *output_ports_[index];
}

const InputPort& System::get_input_port() const {
  if (num_input_ports() != 1) {
    throw std::logic_error("System " + GetSystemPathname() + " has " +
                           std::to_string(num_input_ports()) +
                           " input ports; name the one you mean");
  }
  return *input_ports_[0];
}

const OutputPort& System::get_output_port() const {
  if (num_output_ports() != 1) {
    throw std::logic_error("System " + GetSystemPathname() + " has " +
                           std::to_string(num_output_ports()) +
                           " output ports; name the one you mean");
  }
  return *output_ports_[0];
}

const InputPort& System::GetInputPort(std::string_view name) const {
  for (const auto& port : input_ports_) {
    if (port->get_name() == name) return *port;
  }
  throw std::logic_error("System " + GetSystemPathname() + " has no input port named '" +
                         std::string(name) + "'");
}

const OutputPort& System::GetOutputPort(std::string_view name) const {
  for (const auto& port : output_ports_) {
    if (port->get_name() == name) return *port;
  }
  throw std::logic_error("System " + GetSystemPathname() + " has no output port named '" +
                         std::string(name) + "'");
}

bool System::HasInputPort(std::string_view name) const {
  for (const auto& port : input_ports_) {
    if (port->get_name() == name) return true;
  }
  return false;
}

bool System::HasOutputPort(std::string_view name) const {
  for (const auto& port : output_ports_) {
    if (port->get_name() == name) return true;
  }
  return false;
}

void System::CheckUniquePortName(const std::string& name, bool input) const {
  if (name.empty()) {
    throw std::logic_error("System " + GetSystemPathname() + ": port names must not be empty");
  }
  if (input ? HasInputPort(name) : HasOutputPort(name)) {
    throw std::logic_error("System " + GetSystemPathname() + " already has an " +
                           (input ? "input" : "output") + " port named '" + name + "'");
  }
}

InputPort& System::AddInputPort(std::string name, PortDataType type, int size,
                                std::unique_ptr<AbstractValue> model) {
  CheckUniquePortName(name, true);
  input_ports_.push_back(std::unique_ptr<InputPort>(
      new InputPort(this, num_input_ports(), std::move(name), type, size, std::move(model))));
  return *input_ports_.back();
}

OutputPort& System::AddOutputPort(std::string name, PortDataType type, int size,
                                  std::unique_ptr<AbstractValue> model) {
  CheckUniquePortName(name, false);
  output_ports_.push_back(std::unique_ptr<OutputPort>(
      new OutputPort(this, num_output_ports(), std::move(name), type, size, std::move(model))));
  return *output_ports_.back();
}

void System::ValidateContext(const Context& context) const {
  if (&context.get_system() != this) {
    throw std::logic_error("A context of system " + context.get_system().GetSystemPathname() +
                           " was passed to system " + GetSystemPathname() +
                           "; use Diagram::GetSubsystemContext to find the right one");
  }
}

Context* System::NewContext(const System* system) { return new Context(system); }

void System::InitializeContextPorts(Context* context) const {
  context->fixed_inputs_.resize(input_ports_.size());
}

const AbstractValue* System::EvalInputValue(const Context& context, int index) const {
  const AbstractValue* fixed = context.fixed_inputs_[index].get();
  if (fixed != nullptr) return fixed;
  if (context.parent_ == nullptr) return nullptr;
  const auto& diagram = static_cast<const Diagram&>(context.parent_->get_system());
  return diagram.EvalSubsystemInput(*context.parent_, context.index_in_parent_, index);
}

std::string System::DotId(const System& system) {
  // The path names a system uniquely within its diagram tree; keep it
  // readable and deterministic.
  std::string id = "s";
  for (char c : system.GetSystemPathname()) {
    id += (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
  }
  return id;
}

void System::DoWriteGraphviz(std::ostream& out, const std::string& id) const {
  out << id << " [shape=record, label=\"{{";
  for (int i = 0; i < num_input_ports(); ++i) {
    out << (i ? "|" : "") << "<u" << i << "> " << input_ports_[i]->get_name();
  }
  out << "}|" << get_name() << "|{";
  for (int i = 0; i < num_output_ports(); ++i) {
    out << (i ? "|" : "") << "<y" << i << "> " << output_ports_[i]->get_name();
  }
  out << "}}\"];\n";
}

std::string System::GetGraphvizString() const {
  std::ostringstream out;
  out << "digraph hpomdp {\n  rankdir=LR;\n";
  DoWriteGraphviz(out, DotId(*this));
  out << "}\n";
  return out.str();
}

}  // namespace hpomdp
