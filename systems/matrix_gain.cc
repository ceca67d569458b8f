#include "hpomdp/systems/matrix_gain.h"

#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

Eigen::MatrixXd Identity(int size) {
  if (size <= 0) {
    throw std::invalid_argument("MatrixGain: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  return Eigen::MatrixXd::Identity(size, size);
}

}  // namespace

MatrixGain::MatrixGain(int size) : MatrixGain(Identity(size)) {}

MatrixGain::MatrixGain(const Eigen::MatrixXd& D) : D_(D) {
  if (D_.rows() == 0 || D_.cols() == 0) {
    throw std::invalid_argument("MatrixGain: argument 'D' must not be empty (got " +
                                std::to_string(D_.rows()) + "x" + std::to_string(D_.cols()) + ")");
  }
  if (!D_.allFinite()) throw std::invalid_argument("MatrixGain: argument 'D' must be finite");
  DeclareVectorInputPort("u", static_cast<int>(D_.cols()));
  DeclareVectorOutputPort("y", static_cast<int>(D_.rows()), &MatrixGain::CalcOutput, kInputsTicket);
}

void MatrixGain::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  // noalias: y is never the input (it is this system's own cache value), and
  // without it Eigen would allocate a temporary for the product.
  y->noalias() = D_ * input().Eval(context);
}

}  // namespace hpomdp
