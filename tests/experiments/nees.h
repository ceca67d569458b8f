#pragma once

// The NEES of a belief against the true state when the covariance may be singular, and the
// chi-square bounds the closed-loop tests hold it to. An estimator that knows a coordinate exactly
// (imm's hypotheses pinned on a wall, all of them on the same one) reports variance 0 there: the
// belief is then a Gaussian on the covariance's range, the NEES has the range's dimension as its
// degrees of freedom, and an error off the range is infinitely unlikely (a belief that lies).

#include <Eigen/Dense>

#include <cmath>

#include "tests/estimators/consistency_harness.h"

namespace hpomdp::testing {

struct StepNees {
  double value = 0.0;
  int dof = 0;
};

// The NEES of the truth against N(mean, covariance) with its degrees of freedom: the consistency
// harness's (tests/estimators/consistency_harness.h: on the correlation scale, a coordinate of
// variance 0 counting only if the error lies off it, then infinitely).
inline StepNees Nees(const Eigen::VectorXd& truth, const Eigen::VectorXd& mean,
                     const Eigen::MatrixXd& covariance) {
  StepNees n;
  n.value = Nees(truth - mean, covariance, &n.dof);
  return n;
}

// Chi-square quantiles for 0 to 3 degrees of freedom (0: the error must be exactly on the range,
// NEES 0): p = 0.95, the 5-sigma two-sided Gaussian tail 5.7e-7, and 0.999.
inline double ChiSquare95(int dof) {
  constexpr double q[] = {0.0, 3.841, 5.991, 7.815};
  return q[dof];
}
inline double ChiSquareFiveSigma(int dof) {
  constexpr double q[] = {0.0, 25.0, 28.74, 31.81};
  return q[dof];
}
inline double ChiSquare999(int dof) {
  constexpr double q[] = {0.0, 10.83, 13.82, 16.27};
  return q[dof];
}

// The upper quantile of chi-square(dof) at the standard normal quantile z (Wilson-Hilferty; for
// dof = 100, z = 1.96 it gives 129.56, the exact 0.975 quantile to the digits shown).
inline double ChiSquareUpper(int dof, double z) {
  if (dof == 0) return 0.0;
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

}  // namespace hpomdp::testing
