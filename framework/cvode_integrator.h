#pragma once

#include <memory>
#include <vector>

#include "hpomdp/framework/integrator.h"

namespace hpomdp {

/// SUNDIALS CVODE: variable-order, variable-step BDF or Adams-Moulton with
/// error control (dense direct linear solver), and CVODE's root finding to
/// locate witness crossings. CVODE places a root within
/// 100 * unit_roundoff * (|t| + |h|) of its true time (about 2e-14 * (|t| + |h|)
/// seconds), so event times are as accurate as the integration itself.
class CvodeIntegrator final : public Integrator {
 public:
  enum class Method { kBdf, kAdams };

  CvodeIntegrator(IntegrableSystem* system, int num_states, Method method,
                  double relative_tolerance, double absolute_tolerance, double max_step_size);
  ~CvodeIntegrator() override;

  void Reset(double t0, const Eigen::VectorXd& x0,
             const std::vector<WitnessDirection>& directions) override;
  double IntegrateTo(double t_target, Eigen::VectorXd* x, std::vector<int>* triggered) override;
  long num_derivative_evaluations() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hpomdp
