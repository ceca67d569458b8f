#pragma once

// A user's own blocks: a damped oscillator driven by a force u,
//   p' = v,  v' = -w^2 p - 2 z w v + u,
// in continuous time (DampedOscillator) and stepped every `period` seconds by
// semi-implicit Euler (SampledOscillator). The natural frequency w and the
// damping ratio z are numeric parameter 0, [w, z], so they can change per
// Context. Output "position" = p.

#include <Eigen/Dense>

#include "hpomdp/framework/leaf_system.h"

namespace consumer {

class DampedOscillator final : public hpomdp::LeafSystem {
 public:
  DampedOscillator(double frequency, double damping) {
    DeclareVectorInputPort("u", 1);
    DeclareContinuousState(Eigen::Vector2d(1.0, 0.0));
    DeclareNumericParameter(Eigen::Vector2d(frequency, damping));
    DeclareVectorOutputPort("position", 1, &DampedOscillator::CalcPosition,
                            hpomdp::kContinuousStateTicket);
  }

 private:
  void DoCalcTimeDerivatives(const hpomdp::Context& context, Eigen::VectorXd* xdot) const override {
    const Eigen::VectorXd& x = context.get_continuous_state_vector();
    const Eigen::VectorXd& wz = context.get_numeric_parameter(0);
    (*xdot)(0) = x(1);
    (*xdot)(1) =
        -wz(0) * wz(0) * x(0) - 2.0 * wz(1) * wz(0) * x(1) + get_input_port().Eval(context)(0);
  }
  void CalcPosition(const hpomdp::Context& context, Eigen::VectorXd* p) const {
    (*p)(0) = context.get_continuous_state_vector()(0);
  }
};

class SampledOscillator final : public hpomdp::LeafSystem {
 public:
  SampledOscillator(double frequency, double damping, double period) : period_(period) {
    DeclareVectorInputPort("u", 1);
    DeclareDiscreteState(Eigen::Vector2d(1.0, 0.0));
    DeclareNumericParameter(Eigen::Vector2d(frequency, damping));
    DeclareVectorOutputPort("position", 1, &SampledOscillator::CalcPosition,
                            hpomdp::kDiscreteStateTicket);
    DeclarePeriodicDiscreteUpdateEvent(period, 0.0, &SampledOscillator::Step);
  }

 private:
  hpomdp::EventStatus Step(const hpomdp::Context& context, hpomdp::DiscreteValues* next) const {
    const Eigen::VectorXd& x = context.get_discrete_state(0);
    const Eigen::VectorXd& wz = context.get_numeric_parameter(0);
    const double a =
        -wz(0) * wz(0) * x(0) - 2.0 * wz(1) * wz(0) * x(1) + get_input_port().Eval(context)(0);
    Eigen::VectorXd& x_next = next->get_mutable_value(0);
    x_next(1) = x(1) + period_ * a;
    x_next(0) = x(0) + period_ * x_next(1);
    return hpomdp::EventStatus::Succeeded();
  }
  void CalcPosition(const hpomdp::Context& context, Eigen::VectorXd* p) const {
    (*p)(0) = context.get_discrete_state(0)(0);
  }

  double period_;
};

}  // namespace consumer
