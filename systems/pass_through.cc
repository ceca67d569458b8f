#include "hpomdp/systems/pass_through.h"

#include <stdexcept>
#include <string>

namespace hpomdp {

PassThrough::PassThrough(int size) {
  if (size < 1) {
    throw std::invalid_argument("PassThrough: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  DeclareVectorInputPort("u", size);
  DeclareVectorOutputPort("y", size, &PassThrough::CalcOutput, kInputsTicket);
}

void PassThrough::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = input().Eval(context);
}

}  // namespace hpomdp
