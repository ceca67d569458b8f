#include "hpomdp/framework/diagram_builder.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace hpomdp {

DiagramBuilder::~DiagramBuilder() = default;

void DiagramBuilder::CheckNotBuilt() const {
  if (built_) throw std::logic_error("DiagramBuilder: Build() was already called");
}

void DiagramBuilder::AddSystemImpl(std::unique_ptr<System> system) {
  CheckNotBuilt();
  if (system == nullptr) throw std::logic_error("DiagramBuilder::AddSystem: null system");
  if (system->get_parent() != nullptr) {
    throw std::logic_error("DiagramBuilder::AddSystem: " + system->GetSystemPathname() +
                           " already belongs to a diagram");
  }
  if (system->get_name().empty()) {
    system->set_name("system" + std::to_string(systems_.size()));
  }
  for (const auto& s : systems_) {
    if (s->get_name() == system->get_name()) {
      throw std::logic_error("DiagramBuilder: two systems are named '" + system->get_name() +
                             "'; system names in a diagram must be unique");
    }
  }
  systems_.push_back(std::move(system));
}

int DiagramBuilder::IndexOf(const System& system, const char* what) const {
  for (size_t i = 0; i < systems_.size(); ++i) {
    if (systems_[i].get() == &system) return static_cast<int>(i);
  }
  throw std::logic_error(std::string("DiagramBuilder: the ") + what + " belongs to system '" +
                         system.get_name() +
                         "', which was not added to this builder (a system from another "
                         "builder, or one never added)");
}

void DiagramBuilder::CheckInputFree(const InputPort& input) const {
  const int sys = IndexOf(input.get_system(), "input port");
  const auto key = std::make_pair(sys, input.get_index());
  if (connections_.count(key) || input_exports_.count(key)) {
    throw std::logic_error("DiagramBuilder: " + input.GetFullDescription() +
                           " is already connected; an input can have only one source");
  }
}

void DiagramBuilder::Connect(const OutputPort& source, const InputPort& destination) {
  CheckNotBuilt();
  const int src = IndexOf(source.get_system(), "output port");
  const int dst = IndexOf(destination.get_system(), "input port");
  CheckInputFree(destination);
  if (source.get_data_type() != destination.get_data_type()) {
    throw std::logic_error("DiagramBuilder: cannot connect " + source.GetFullDescription() +
                           " to " + destination.GetFullDescription() +
                           ": one is a vector port and the other abstract");
  }
  if (source.get_data_type() == PortDataType::kVector && source.size() != destination.size()) {
    throw std::logic_error("DiagramBuilder: size mismatch connecting " +
                           source.GetFullDescription() + " (size " + std::to_string(source.size()) +
                           ") to " + destination.GetFullDescription() + " (size " +
                           std::to_string(destination.size()) + ")");
  }
  if (source.get_data_type() == PortDataType::kAbstract &&
      source.model_value().type_info() != destination.model_value().type_info()) {
    throw std::logic_error("DiagramBuilder: type mismatch connecting " +
                           source.GetFullDescription() + " (" + source.model_value().type_name() +
                           ") to " + destination.GetFullDescription() + " (" +
                           destination.model_value().type_name() + ")");
  }
  connections_[{dst, destination.get_index()}] = {src, source.get_index()};
}

void DiagramBuilder::Connect(const System& source, const System& destination) {
  Connect(source.get_output_port(), destination.get_input_port());
}

int DiagramBuilder::ExportInput(const InputPort& input, std::string name) {
  CheckNotBuilt();
  CheckInputFree(input);
  if (name.empty()) name = input.get_system().get_name() + "_" + input.get_name();
  if (std::find(exported_input_names_.begin(), exported_input_names_.end(), name) !=
      exported_input_names_.end()) {
    throw std::logic_error("DiagramBuilder: the diagram already has an input port named '" + name +
                           "'");
  }
  exported_input_names_.push_back(name);
  const int index = static_cast<int>(exported_input_names_.size()) - 1;
  input_exports_[{IndexOf(input.get_system(), "input port"), input.get_index()}] = index;
  return index;
}

void DiagramBuilder::ConnectInput(int diagram_input, const InputPort& input) {
  CheckNotBuilt();
  if (diagram_input < 0 || diagram_input >= static_cast<int>(exported_input_names_.size())) {
    throw std::logic_error("DiagramBuilder::ConnectInput: no exported input " +
                           std::to_string(diagram_input));
  }
  CheckInputFree(input);
  input_exports_[{IndexOf(input.get_system(), "input port"), input.get_index()}] = diagram_input;
}

int DiagramBuilder::ExportOutput(const OutputPort& output, std::string name) {
  CheckNotBuilt();
  const int sys = IndexOf(output.get_system(), "output port");
  if (name.empty()) name = output.get_system().get_name() + "_" + output.get_name();
  if (std::find(exported_output_names_.begin(), exported_output_names_.end(), name) !=
      exported_output_names_.end()) {
    throw std::logic_error("DiagramBuilder: the diagram already has an output port named '" + name +
                           "'");
  }
  exported_output_names_.push_back(name);
  exported_outputs_.emplace_back(sys, output.get_index());
  return static_cast<int>(exported_outputs_.size()) - 1;
}

bool DiagramBuilder::IsConnectedOrExported(const InputPort& input) const {
  const auto key = std::make_pair(IndexOf(input.get_system(), "input port"), input.get_index());
  return connections_.count(key) > 0 || input_exports_.count(key) > 0;
}

void DiagramBuilder::ThrowIfAlgebraicLoop(const Diagram& diagram) const {
  // Nodes are subsystem output ports; an edge runs from an output to every
  // output of the system it feeds that has direct feedthrough from that input.
  const int n = static_cast<int>(systems_.size());
  std::vector<std::vector<int>> color(n);  // 0 white, 1 on stack, 2 done
  for (int i = 0; i < n; ++i) color[i].assign(systems_[i]->num_output_ports(), 0);
  std::vector<std::string> stack;
  std::function<void(int, int)> visit = [&](int sys, int out) {
    color[sys][out] = 1;
    stack.push_back(systems_[sys]->get_output_port(out).GetFullDescription());
    for (const auto& [dst, src] : connections_) {
      if (src.first != sys || src.second != out) continue;
      const System& target = *systems_[dst.first];
      for (int y = 0; y < target.num_output_ports(); ++y) {
        if (!target.HasDirectFeedthrough(dst.second, y)) continue;
        if (color[dst.first][y] == 1) {
          const std::string start = target.get_output_port(y).GetFullDescription();
          std::string message =
              "DiagramBuilder: algebraic loop in diagram " + diagram.GetSystemPathname() + ": ";
          auto it = std::find(stack.begin(), stack.end(), start);
          for (; it != stack.end(); ++it) message += *it + " -> ";
          message += start;
          throw std::logic_error(message);
        }
        if (color[dst.first][y] == 0) visit(dst.first, y);
      }
    }
    stack.pop_back();
    color[sys][out] = 2;
  };
  for (int i = 0; i < n; ++i) {
    for (int y = 0; y < systems_[i]->num_output_ports(); ++y) {
      if (color[i][y] == 0) visit(i, y);
    }
  }
}

std::unique_ptr<Diagram> DiagramBuilder::Build(std::string name) {
  CheckNotBuilt();
  std::unique_ptr<Diagram> diagram(new Diagram());
  diagram->set_name(std::move(name));
  ThrowIfAlgebraicLoop(*diagram);
  built_ = true;
  const int n = static_cast<int>(systems_.size());
  diagram->input_sources_.resize(n);
  for (int i = 0; i < n; ++i) {
    diagram->input_sources_[i].resize(systems_[i]->num_input_ports());
  }
  for (const auto& [dst, src] : connections_) {
    auto& entry = diagram->input_sources_[dst.first][dst.second];
    entry.kind = Diagram::InputSource::kOutput;
    entry.system = src.first;
    entry.port = src.second;
  }
  diagram->exported_inputs_.resize(exported_input_names_.size());
  for (const auto& [dst, index] : input_exports_) {
    auto& entry = diagram->input_sources_[dst.first][dst.second];
    entry.kind = Diagram::InputSource::kExportedInput;
    entry.port = index;
    diagram->exported_inputs_[index].push_back({dst.first, dst.second});
  }
  for (size_t i = 0; i < exported_input_names_.size(); ++i) {
    const auto& first = diagram->exported_inputs_[i].front();
    const InputPort& inner = systems_[first.system]->get_input_port(first.port);
    diagram->AddInputPort(exported_input_names_[i], inner.get_data_type(), inner.size(),
                          inner.model_value().Clone());
  }
  for (size_t i = 0; i < exported_outputs_.size(); ++i) {
    const OutputPort& inner =
        systems_[exported_outputs_[i].first]->get_output_port(exported_outputs_[i].second);
    diagram->AddOutputPort(exported_output_names_[i], inner.get_data_type(), inner.size(),
                           inner.model_value().Clone());
    diagram->exported_outputs_.push_back({exported_outputs_[i].first, exported_outputs_[i].second});
  }
  for (auto& s : systems_) {
    s->parent_ = diagram.get();
    diagram->subsystems_.push_back(std::move(s));
  }
  systems_.clear();
  return diagram;
}

}  // namespace hpomdp
