#pragma once

// Small leaf systems used only by the framework tests, so the framework is
// tested without the primitives of systems/.

#include <Eigen/Dense>
#include <atomic>
#include <string>
#include <vector>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp::test {

class Constant final : public LeafSystem {
 public:
  explicit Constant(Eigen::VectorXd value) : value_(std::move(value)) {
    DeclareVectorOutputPort("y", static_cast<int>(value_.size()), &Constant::Calc, kNothingTicket);
  }

 private:
  void Calc(const Context&, Eigen::VectorXd* y) const { *y = value_; }
  Eigen::VectorXd value_;
};

class MatrixGain final : public LeafSystem {
 public:
  explicit MatrixGain(Eigen::MatrixXd D) : D_(std::move(D)) {
    DeclareVectorInputPort("u", static_cast<int>(D_.cols()));
    DeclareVectorOutputPort("y", static_cast<int>(D_.rows()), &MatrixGain::Calc, kInputsTicket);
  }
  mutable std::atomic<int> calls{0};

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    ++calls;
    *y = D_ * get_input_port().Eval(context);
  }
  Eigen::MatrixXd D_;
};

class Adder2 final : public LeafSystem {
 public:
  explicit Adder2(int size) {
    DeclareVectorInputPort("a", size);
    DeclareVectorInputPort("b", size);
    DeclareVectorOutputPort("sum", size, &Adder2::Calc, kInputsTicket);
  }

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    *y = get_input_port(0).Eval(context) + get_input_port(1).Eval(context);
  }
};

class Through final : public LeafSystem {
 public:
  explicit Through(int size) {
    DeclareVectorInputPort("u", size);
    DeclareVectorOutputPort("y", size, &Through::Calc, kInputsTicket);
  }

 private:
  void Calc(const Context& context, Eigen::VectorXd* y) const {
    *y = get_input_port().Eval(context);
  }
};

/// x' = A x, output y = x.
class LinearOde final : public LeafSystem {
 public:
  LinearOde(Eigen::MatrixXd A, const Eigen::VectorXd& x0) : A_(std::move(A)) {
    DeclareContinuousState(x0);
    DeclareVectorOutputPort("x", static_cast<int>(x0.size()), &LinearOde::CalcX,
                            kContinuousStateTicket);
  }

 private:
  void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const override {
    *xdot = A_ * context.get_continuous_state_vector();
  }
  void CalcX(const Context& context, Eigen::VectorXd* x) const {
    *x = context.get_continuous_state_vector();
  }
  Eigen::MatrixXd A_;
};

}  // namespace hpomdp::test
