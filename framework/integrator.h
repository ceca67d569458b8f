#pragma once

#include <Eigen/Dense>
#include <vector>

#include "hpomdp/framework/witness_function.h"

namespace hpomdp {

/// What an Integrator integrates: the flattened continuous state of a diagram
/// and the witness functions active over the current interval.
class IntegrableSystem {
 public:
  virtual ~IntegrableSystem() = default;
  virtual void CalcDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> xdot) = 0;
  virtual void CalcWitnesses(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> w) = 0;
};

/// Advances continuous state between events. Implementations: CVODE (error
/// controlled, root finding) and fixed-step Runge-Kutta 4.
class Integrator {
 public:
  virtual ~Integrator() = default;

  /// Starts (or restarts, after an event changed the state) at (t0, x0) with
  /// the given witness directions.
  virtual void Reset(double t0, const Eigen::VectorXd& x0,
                     const std::vector<WitnessDirection>& directions) = 0;

  /// Integrates toward t_target. Returns the time reached: t_target, or the
  /// time of the first triggering witness crossing, whose indices are put in
  /// `triggered` (empty otherwise). `x` receives the state at that time.
  virtual double IntegrateTo(double t_target, Eigen::VectorXd* x, std::vector<int>* triggered) = 0;

  /// Number of right-hand-side evaluations so far.
  virtual long num_derivative_evaluations() const = 0;
};

}  // namespace hpomdp
