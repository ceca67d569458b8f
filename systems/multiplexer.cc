#include "hpomdp/systems/multiplexer.h"

#include <stdexcept>
#include <string>

#include "hpomdp/systems/indexed_port_name.h"

namespace hpomdp {

namespace {

std::vector<int> ScalarSizes(int num_scalar_inputs) {
  if (num_scalar_inputs < 1) {
    throw std::invalid_argument(
        "Multiplexer: argument 'num_scalar_inputs' must be at least 1 (got " +
        std::to_string(num_scalar_inputs) + ")");
  }
  return std::vector<int>(num_scalar_inputs, 1);
}

}  // namespace

Multiplexer::Multiplexer(int num_scalar_inputs) : Multiplexer(ScalarSizes(num_scalar_inputs)) {}

Multiplexer::Multiplexer(std::vector<int> input_sizes) : sizes_(std::move(input_sizes)) {
  if (sizes_.empty()) {
    throw std::invalid_argument("Multiplexer: argument 'input_sizes' must not be empty");
  }
  int total = 0;
  for (size_t i = 0; i < sizes_.size(); ++i) {
    if (sizes_[i] < 1) {
      throw std::invalid_argument("Multiplexer: argument 'input_sizes'[" + std::to_string(i) +
                                  "] must be positive (got " + std::to_string(sizes_[i]) + ")");
    }
    DeclareVectorInputPort(IndexedPortName('u', static_cast<int>(i)), sizes_[i]);
    total += sizes_[i];
  }
  DeclareVectorOutputPort("y0", total, &Multiplexer::CalcOutput, kInputsTicket);
}

void Multiplexer::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  int start = 0;
  for (size_t i = 0; i < sizes_.size(); ++i) {
    y->segment(start, sizes_[i]) = get_input_port(static_cast<int>(i)).Eval(context);
    start += sizes_[i];
  }
}

}  // namespace hpomdp
