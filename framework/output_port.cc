#include "hpomdp/framework/output_port.h"

#include <stdexcept>

#include "hpomdp/framework/context.h"
#include "hpomdp/framework/system.h"

namespace hpomdp {

OutputPort::OutputPort(const System* system, int index, std::string name, PortDataType type,
                       int size, std::unique_ptr<AbstractValue> model)
    : system_(system),
      index_(index),
      name_(std::move(name)),
      data_type_(type),
      size_(size),
      model_(std::move(model)) {}

std::string OutputPort::GetFullDescription() const {
  return "output port '" + name_ + "' of system " + system_->GetSystemPathname();
}

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  system_->ValidateContext(context);
  return system_->DoEvalOutput(context, index_);
}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  if (data_type_ != PortDataType::kVector) {
    throw std::logic_error(GetFullDescription() + " is abstract (" + model_->type_name() +
                           "); use Eval<T>()");
  }
  return static_cast<const Value<Eigen::VectorXd>&>(EvalAbstract(context)).get();
}

}  // namespace hpomdp
