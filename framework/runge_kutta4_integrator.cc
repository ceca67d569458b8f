#include "hpomdp/framework/runge_kutta4_integrator.h"

#include <algorithm>
#include <stdexcept>

namespace hpomdp {

RungeKutta4Integrator::RungeKutta4Integrator(IntegrableSystem* system, int num_states,
                                             double step_size)
    : system_(system), step_size_(step_size) {
  if (!(step_size > 0)) {
    throw std::invalid_argument("RungeKutta4Integrator: step size must be positive");
  }
  x_.setZero(num_states);
  k1_ = k2_ = k3_ = k4_ = tmp_ = x_;
}

void RungeKutta4Integrator::Reset(double t0, const Eigen::VectorXd& x0,
                                  const std::vector<WitnessDirection>& directions) {
  t_ = t0;
  x_ = x0;
  directions_ = directions;
  w0_.resize(static_cast<int>(directions.size()));
  w1_.resize(w0_.size());
  if (w0_.size() > 0) system_->CalcWitnesses(t_, x_, w0_);
}

double RungeKutta4Integrator::IntegrateTo(double t_target, Eigen::VectorXd* x,
                                          std::vector<int>* triggered) {
  triggered->clear();
  while (t_ < t_target) {
    // The last step is shortened to land on t_target exactly.
    const double h = std::min(step_size_, t_target - t_);
    const double t_next = (t_target - t_ <= step_size_) ? t_target : t_ + h;
    system_->CalcDerivatives(t_, x_, k1_);
    tmp_ = x_ + 0.5 * h * k1_;
    system_->CalcDerivatives(t_ + 0.5 * h, tmp_, k2_);
    tmp_ = x_ + 0.5 * h * k2_;
    system_->CalcDerivatives(t_ + 0.5 * h, tmp_, k3_);
    tmp_ = x_ + h * k3_;
    system_->CalcDerivatives(t_next, tmp_, k4_);
    evaluations_ += 4;
    x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    t_ = t_next;
    if (w0_.size() > 0) {
      system_->CalcWitnesses(t_, x_, w1_);
      for (int i = 0; i < w0_.size(); ++i) {
        if (IsWitnessTriggered(directions_[i], w0_(i), w1_(i))) triggered->push_back(i);
      }
      w0_ = w1_;
      if (!triggered->empty()) break;
    }
  }
  *x = x_;
  return t_;
}

}  // namespace hpomdp
