#include "hpomdp/framework/output_port.h"

#include <stdexcept>

#include "hpomdp/framework/context.h"
#include "hpomdp/framework/system.h"

namespace hpomdp {

OutputPort::OutputPort(const System* system, int index, std::string name, PortDataType type,
                       int size, std::unique_ptr<AbstractValue> model)
    : PortBase("output", system, index, std::move(name), type, size, std::move(model)) {}

const AbstractValue& OutputPort::EvalAbstract(const Context& context) const {
  system_->ValidateContext(context);
  return system_->DoEvalOutput(context, index_);
}

const Eigen::VectorXd& OutputPort::Eval(const Context& context) const {
  ThrowIfAbstract();
  return static_cast<const Value<Eigen::VectorXd>&>(EvalAbstract(context)).get();
}

}  // namespace hpomdp
