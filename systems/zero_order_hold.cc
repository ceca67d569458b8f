#include "hpomdp/systems/zero_order_hold.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hpomdp {

ZeroOrderHold::ZeroOrderHold(double period, int size, double offset)
    : period_(period), offset_(offset) {
  if (!(period > 0) || !std::isfinite(period)) {
    throw std::invalid_argument(
        "ZeroOrderHold: argument 'period' must be positive and finite "
        "(got " +
        std::to_string(period) + ")");
  }
  if (!(offset >= 0) || !std::isfinite(offset)) {
    throw std::invalid_argument(
        "ZeroOrderHold: argument 'offset' must be non-negative and "
        "finite (got " +
        std::to_string(offset) + ")");
  }
  if (size < 1) {
    throw std::invalid_argument("ZeroOrderHold: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  DeclareVectorInputPort("u", size);
  DeclareDiscreteState(size);
  DeclareVectorOutputPort("y", size, &ZeroOrderHold::CalcOutput, kDiscreteStateTicket);
  DeclarePeriodicDiscreteUpdateEvent(period, offset, &ZeroOrderHold::Sample);
}

void ZeroOrderHold::SetHeldValue(Context* context, const Eigen::VectorXd& value) const {
  ValidateContext(*context);
  if (value.size() != output().size()) {
    throw std::invalid_argument(
        "ZeroOrderHold " + GetSystemPathname() + ": SetHeldValue got a value of size " +
        std::to_string(value.size()) + " but the hold has size " + std::to_string(output().size()));
  }
  context->get_mutable_discrete_state(0) = value;
}

EventStatus ZeroOrderHold::Sample(const Context& context, DiscreteValues* held) const {
  held->get_mutable_value(0) = input().Eval(context);
  return EventStatus::Succeeded();
}

void ZeroOrderHold::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_discrete_state(0);
}

}  // namespace hpomdp
