#include "hpomdp/systems/constant_vector_source.h"

#include <stdexcept>
#include <string>

namespace hpomdp {

ConstantVectorSource::ConstantVectorSource(const Eigen::VectorXd& value) {
  if (value.size() == 0) {
    throw std::invalid_argument("ConstantVectorSource: argument 'value' must not be empty");
  }
  if (!value.allFinite()) {
    throw std::invalid_argument("ConstantVectorSource: argument 'value' must be finite");
  }
  DeclareNumericParameter(value);
  DeclareVectorOutputPort("y0", static_cast<int>(value.size()), &ConstantVectorSource::CalcOutput,
                          kParametersTicket);
}

const Eigen::VectorXd& ConstantVectorSource::get_source_value(const Context& context) const {
  ValidateContext(context);
  return context.get_numeric_parameter(0);
}

void ConstantVectorSource::SetSourceValue(Context* context, const Eigen::VectorXd& value) const {
  ValidateContext(*context);
  if (value.size() != output().size()) {
    throw std::invalid_argument("ConstantVectorSource " + GetSystemPathname() +
                                ": SetSourceValue got a value of size " +
                                std::to_string(value.size()) + " but the output has size " +
                                std::to_string(output().size()));
  }
  context->get_mutable_numeric_parameter(0) = value;
}

void ConstantVectorSource::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_numeric_parameter(0);
}

}  // namespace hpomdp
