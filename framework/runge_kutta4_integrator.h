#pragma once

#include <vector>

#include "hpomdp/framework/integrator.h"

namespace hpomdp {

/// Classical fixed-step Runge-Kutta 4. Witness functions are checked at the
/// end of every step and a crossing is reported at that step's end: the event
/// time is late by up to one step (no localization). Use CVODE where event
/// times matter; this one is for tests and for users who want a fixed step.
class RungeKutta4Integrator final : public Integrator {
 public:
  RungeKutta4Integrator(IntegrableSystem* system, int num_states, double step_size);

  void Reset(double t0, const Eigen::VectorXd& x0,
             const std::vector<WitnessDirection>& directions) override;
  double IntegrateTo(double t_target, Eigen::VectorXd* x, std::vector<int>* triggered) override;
  long num_derivative_evaluations() const override { return evaluations_; }

 private:
  IntegrableSystem* system_;
  double step_size_;
  double t_ = 0.0;
  std::vector<WitnessDirection> directions_;
  Eigen::VectorXd x_, k1_, k2_, k3_, k4_, tmp_, w0_, w1_;
  long evaluations_ = 0;
};

}  // namespace hpomdp
