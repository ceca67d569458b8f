#include "hpomdp/systems/bouncing_ball.h"

#include <cmath>
#include <stdexcept>

namespace hpomdp {

BouncingBall::BouncingBall(double height, double restitution, double gravity)
    : height_(height), restitution_(restitution), gravity_(gravity) {
  if (!(height > 0) || !(restitution >= 0 && restitution < 1) || !(gravity > 0)) {
    throw std::invalid_argument(
        "BouncingBall: needs height > 0, 0 <= restitution < 1 and gravity > 0");
  }
  DeclareContinuousState(Eigen::Vector2d(height, 0.0));
  DeclareAbstractState(std::vector<double>{});
  DeclareVectorOutputPort("state", 2, &BouncingBall::CalcState, kContinuousStateTicket);
  touchdown_ = MakeWitnessFunction("touchdown", WitnessDirection::kPositiveThenNonPositive,
                                   &BouncingBall::Height, &BouncingBall::Bounce);
}

const std::vector<double>& BouncingBall::impact_times(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_state<std::vector<double>>(0);
}

std::vector<double> BouncingBall::AnalyticImpactTimes(int count) const {
  std::vector<double> times;
  const double t1 = std::sqrt(2.0 * height_ / gravity_);
  double t = t1;
  for (int k = 0; k < count; ++k) {
    times.push_back(t);
    t += 2.0 * std::pow(restitution_, k + 1) * t1;
  }
  return times;
}

void BouncingBall::DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* xdot) const {
  (*xdot)(0) = context.get_continuous_state_vector()(1);
  (*xdot)(1) = -gravity_;
}

void BouncingBall::DoGetWitnessFunctions(const Context&,
                                         std::vector<const WitnessFunction*>* witnesses) const {
  witnesses->push_back(touchdown_.get());
}

void BouncingBall::CalcState(const Context& context, Eigen::VectorXd* x) const {
  *x = context.get_continuous_state_vector();
}

double BouncingBall::Height(const Context& context) const {
  return context.get_continuous_state_vector()(0);
}

EventStatus BouncingBall::Bounce(const Context& context, State* state) const {
  Eigen::VectorXd& x = state->get_mutable_continuous_state();
  x(0) = 0.0;
  x(1) = -restitution_ * x(1);
  state->get_mutable_abstract_state<std::vector<double>>(0).push_back(context.get_time());
  return EventStatus::Succeeded();
}

}  // namespace hpomdp
