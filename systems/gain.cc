#include "hpomdp/systems/gain.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

Eigen::VectorXd CheckedGain(double k, int size) {
  if (size <= 0) {
    throw std::invalid_argument("Gain: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  if (!std::isfinite(k)) throw std::invalid_argument("Gain: argument 'k' must be finite");
  return Eigen::VectorXd::Constant(size, k);
}

}  // namespace

Gain::Gain(double k, int size) : Gain(CheckedGain(k, size)) {}

Gain::Gain(const Eigen::VectorXd& k) : k_(k) {
  if (k_.size() == 0) throw std::invalid_argument("Gain: argument 'k' must not be empty");
  if (!k_.allFinite()) throw std::invalid_argument("Gain: argument 'k' must be finite");
  const int size = static_cast<int>(k_.size());
  DeclareVectorInputPort("u", size);
  DeclareVectorOutputPort("y", size, &Gain::CalcOutput, kInputsTicket);
}

void Gain::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = k_.cwiseProduct(input().Eval(context));
}

}  // namespace hpomdp
