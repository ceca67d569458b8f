#include "hpomdp/systems/adder.h"

#include <stdexcept>
#include <string>

#include "hpomdp/systems/indexed_port_name.h"

namespace hpomdp {

Adder::Adder(int num_inputs, int size) {
  if (num_inputs < 1) {
    throw std::invalid_argument("Adder: argument 'num_inputs' must be at least 1 (got " +
                                std::to_string(num_inputs) + ")");
  }
  if (size < 1) {
    throw std::invalid_argument("Adder: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  for (int i = 0; i < num_inputs; ++i) DeclareVectorInputPort(IndexedPortName('u', i), size);
  DeclareVectorOutputPort("sum", size, &Adder::CalcSum, kInputsTicket);
}

void Adder::CalcSum(const Context& context, Eigen::VectorXd* sum) const {
  *sum = get_input_port(0).Eval(context);
  for (int i = 1; i < num_input_ports(); ++i) *sum += get_input_port(i).Eval(context);
}

}  // namespace hpomdp
