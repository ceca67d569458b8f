#include "hpomdp/framework/input_port.h"

#include <stdexcept>

#include "hpomdp/framework/context.h"
#include "hpomdp/framework/system.h"

namespace hpomdp {

InputPort::InputPort(const System* system, int index, std::string name, PortDataType type, int size,
                     std::unique_ptr<AbstractValue> model)
    : PortBase("input", system, index, std::move(name), type, size, std::move(model)) {}

const AbstractValue& InputPort::EvalAbstract(const Context& context) const {
  system_->ValidateContext(context);
  const AbstractValue* value = system_->EvalInputValue(context, index_);
  if (value == nullptr) {
    throw std::logic_error(GetFullDescription() + " is not connected and has no fixed value");
  }
  return *value;
}

const Eigen::VectorXd& InputPort::Eval(const Context& context) const {
  ThrowIfAbstract();
  // Connections and fixed values are type-checked when made.
  return static_cast<const Value<Eigen::VectorXd>&>(EvalAbstract(context)).get();
}

bool InputPort::HasValue(const Context& context) const {
  system_->ValidateContext(context);
  return system_->EvalInputValue(context, index_) != nullptr;
}

void InputPort::FixValue(Context* context, const Eigen::VectorXd& value) const {
  if (data_type_ == PortDataType::kVector && value.size() != size_) {
    throw std::logic_error(GetFullDescription() + " has size " + std::to_string(size_) +
                           " but the fixed value has size " + std::to_string(value.size()));
  }
  FixAbstractValue(context, Value<Eigen::VectorXd>(value));
}

void InputPort::FixAbstractValue(Context* context, const AbstractValue& value) const {
  system_->ValidateContext(*context);
  if (value.type_info() != model_->type_info()) {
    throw std::logic_error(GetFullDescription() + " holds " + model_->type_name() +
                           " but the fixed value is " + value.type_name());
  }
  if (data_type_ == PortDataType::kVector && value.get_value<Eigen::VectorXd>().size() != size_) {
    throw std::logic_error(GetFullDescription() + " has size " + std::to_string(size_) +
                           " but the fixed value has size " +
                           std::to_string(value.get_value<Eigen::VectorXd>().size()));
  }
  auto& slot = context->fixed_inputs_[index_];
  if (slot) {
    slot->SetFrom(value);
  } else {
    slot = value.Clone();
  }
  context->MarkChanged(kNothingTicket);
}

}  // namespace hpomdp
