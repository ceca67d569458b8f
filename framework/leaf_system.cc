#include "hpomdp/framework/leaf_system.h"

#include <cmath>
#include <stdexcept>
#include <typeinfo>

namespace hpomdp {

LeafSystem::~LeafSystem() = default;

std::unique_ptr<Context> LeafSystem::CreateDefaultContext() const {
  std::unique_ptr<Context> context(NewContext(this));
  InitializeContextPorts(context.get());
  context->numeric_parameters_ = default_numeric_parameters_;
  context->abstract_parameters_ = default_abstract_parameters_;
  context->cache_.resize(output_calcs_.size() + cache_models_.size());
  for (size_t i = 0; i < output_calcs_.size(); ++i) {
    context->cache_[i].value = get_output_port(static_cast<int>(i)).Allocate();
    context->cache_[i].prerequisites = output_prerequisites_[i];
  }
  for (size_t i = 0; i < cache_models_.size(); ++i) {
    auto& slot = context->cache_[output_calcs_.size() + i];
    slot.value = cache_models_[i]->Clone();
    slot.prerequisites = kNothingTicket;
  }
  SetDefaultState(context.get());
  return context;
}

void LeafSystem::SetDefaultState(Context* context) const {
  ValidateContext(*context);
  State& state = context->get_mutable_state();
  state.get_mutable_continuous_state() = default_continuous_;
  state.get_mutable_discrete_state() = DiscreteValues(default_discrete_);
  state.get_mutable_abstract_state() = default_abstract_;
}

bool LeafSystem::HasDirectFeedthrough(int input, int output) const {
  get_input_port(input);  // range checks
  get_output_port(output);
  return (output_prerequisites_[output] & kInputsTicket) != 0;
}

void LeafSystem::CalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const {
  ValidateContext(context);
  derivatives->resize(num_continuous_states());
  if (num_continuous_states() > 0) DoCalcTimeDerivatives(context, derivatives);
}

void LeafSystem::DoCalcTimeDerivatives(const Context&, Eigen::VectorXd*) const {
  throw std::logic_error("System " + GetSystemPathname() +
                         " declares continuous state but does not override "
                         "DoCalcTimeDerivatives");
}

void LeafSystem::GetWitnessFunctions(const Context& context,
                                     std::vector<const WitnessFunction*>* witnesses) const {
  ValidateContext(context);
  DoGetWitnessFunctions(context, witnesses);
}

void LeafSystem::DoGetWitnessFunctions(const Context&, std::vector<const WitnessFunction*>*) const {
}

void LeafSystem::DeclareContinuousState(const Eigen::VectorXd& initial) {
  if (default_continuous_.size() != 0) {
    throw std::logic_error("System " + GetSystemPathname() +
                           ": continuous state may be declared only once");
  }
  default_continuous_ = initial;
}

int LeafSystem::DeclareDiscreteState(const Eigen::VectorXd& initial) {
  default_discrete_.push_back(initial);
  return static_cast<int>(default_discrete_.size()) - 1;
}

int LeafSystem::DeclareNumericParameter(const Eigen::VectorXd& value) {
  default_numeric_parameters_.push_back(value);
  return static_cast<int>(default_numeric_parameters_.size()) - 1;
}

const InputPort& LeafSystem::DeclareVectorInputPort(std::string name, int size) {
  if (size < 0) throw std::logic_error("DeclareVectorInputPort: negative size");
  return AddInputPort(std::move(name), PortDataType::kVector, size,
                      std::make_unique<Value<Eigen::VectorXd>>(Eigen::VectorXd::Zero(size)));
}

const OutputPort& LeafSystem::AddVectorOutput(std::string name, int size, CalcFunction calc,
                                              unsigned prerequisites) {
  if (size < 0) throw std::logic_error("DeclareVectorOutputPort: negative size");
  return AddOutput(std::move(name), PortDataType::kVector, size,
                   std::make_unique<Value<Eigen::VectorXd>>(Eigen::VectorXd::Zero(size)),
                   std::move(calc), prerequisites);
}

const OutputPort& LeafSystem::AddOutput(std::string name, PortDataType type, int size,
                                        std::unique_ptr<AbstractValue> model, CalcFunction calc,
                                        unsigned prerequisites) {
  const OutputPort& port = AddOutputPort(std::move(name), type, size, std::move(model));
  output_calcs_.push_back(std::move(calc));
  output_prerequisites_.push_back(prerequisites);
  return port;
}

void LeafSystem::AddPeriodic(double period, double offset, Event event) {
  if (!(period > 0) || !std::isfinite(period) || !(offset >= 0) || !std::isfinite(offset)) {
    // The block's type too: a block declares its events in its constructor, before it is named.
    throw std::invalid_argument(
        "System " + GetSystemPathname() + " (" + NiceTypeName(typeid(*this)) +
        "): a periodic event needs period > 0 and offset >= 0 (got "
        "period " +
        std::to_string(period) + ", offset " + std::to_string(offset) + ")");
  }
  event.trigger = TriggerType::kPeriodic;
  event.period = period;
  event.offset = offset;
  events_.push_back(std::move(event));
}

void LeafSystem::AddTriggered(TriggerType trigger, Event event) {
  event.trigger = trigger;
  events_.push_back(std::move(event));
}

const AbstractValue& LeafSystem::DoEvalOutput(const Context& context, int index) const {
  Context::CacheSlot& slot = context.cache_[index];
  if (!context.IsCurrent(slot)) {
    output_calcs_[index](context, slot.value.get());
    context.Stamp(&slot);
  }
  return *slot.value;
}

AbstractValue& LeafSystem::MutableCacheSlotValue(const Context& context, int index) const {
  ValidateContext(context);
  return *context.cache_.at(output_calcs_.size() + index).value;
}

}  // namespace hpomdp
